#include "common/scene/ply_check.h"

#include <cctype>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>
#include <vector>

#include "common/scene/scene_limits.h"

namespace sda {
namespace {

struct Property {
  int size = 0;        // bytes of the value (or of each list item)
  int count_size = 0;  // > 0: a list, whose count takes this many bytes
  bool integer = false;
  bool count_integer = false;
  std::string name;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

// Bytes and integer-ness of a PLY scalar type; size 0 for an unknown name.
std::pair<int, bool> scalar(const std::string& type) {
  static const std::map<std::string, std::pair<int, bool>> types{
      {"char", {1, true}},   {"int8", {1, true}},     {"uchar", {1, true}},   {"uint8", {1, true}},
      {"short", {2, true}},  {"int16", {2, true}},    {"ushort", {2, true}},  {"uint16", {2, true}},
      {"int", {4, true}},    {"int32", {4, true}},    {"uint", {4, true}},    {"uint32", {4, true}},
      {"float", {4, false}}, {"float32", {4, false}}, {"double", {8, false}}, {"float64", {8, false}}};
  const auto it = types.find(type);
  return it == types.end() ? std::pair<int, bool>{0, false} : it->second;
}

// Reads the body's values one at a time, ASCII or binary.
class Values {
 public:
  Values(const std::string& bytes, std::size_t at, int format) : bytes_(bytes), at_(at), format_(format) {}
  // The next value as a double; false when the body has ended or the value is not a number.
  bool next(int size, bool integer, double& value) {
    if (format_ == 0) {
      while (at_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[at_]))) ++at_;
      if (at_ >= bytes_.size()) return false;
      std::size_t end = at_;
      while (end < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[end]))) ++end;
      const std::string token = bytes_.substr(at_, end - at_);
      at_ = end;
      char* stop = nullptr;
      value = std::strtod(token.c_str(), &stop);
      return *stop == '\0' && std::isfinite(value) && (!integer || value == std::floor(value));
    }
    if (bytes_.size() - at_ < static_cast<std::size_t>(size)) return false;
    unsigned char b[8];
    std::memcpy(b, bytes_.data() + at_, static_cast<std::size_t>(size));
    at_ += static_cast<std::size_t>(size);
    if (format_ == 2)  // big-endian: turn into little
      for (int i = 0; i < size / 2; ++i) std::swap(b[i], b[size - 1 - i]);
    std::uint64_t u = 0;
    for (int i = size - 1; i >= 0; --i) u = (u << 8) | b[i];
    if (!integer) {
      if (size == 4) {
        float f;
        std::uint32_t u32 = static_cast<std::uint32_t>(u);
        std::memcpy(&f, &u32, 4);
        value = f;
      } else {
        std::memcpy(&value, &u, 8);
      }
      return true;  // non-finite vertices are refused after loading, with their values
    }
    value = static_cast<double>(u);  // counts and indices: read as unsigned, range-checked by the caller
    return true;
  }

 private:
  const std::string& bytes_;
  std::size_t at_;
  int format_;  // 0 ascii, 1 binary little-endian, 2 binary big-endian
};

}  // namespace

std::string ply_problem(const std::string& bytes) {
  const std::size_t end = bytes.find("\nend_header");
  if (bytes.rfind("ply", 0) != 0 || end == std::string::npos) return "is not a PLY file (no ply ... end_header)";
  const std::size_t body = bytes.find('\n', end + 1);
  if (body == std::string::npos) return "ends in its header";
  const std::string last = bytes.substr(end + 1, body - end - 1);
  if (last != "end_header" && last != "end_header\r") return "has '" + last + "' for its end_header line";
  std::istringstream header(bytes.substr(0, end));
  std::string line;
  int format = -1;
  std::vector<Element> elements;
  while (std::getline(header, line)) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "ply" || keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      std::string name;
      words >> name;
      format = name == "ascii" ? 0 : name == "binary_little_endian" ? 1 : name == "binary_big_endian" ? 2 : -1;
      if (format < 0) return "has the unknown PLY format '" + name + "'";
    } else if (keyword == "element") {
      Element e;
      std::string count;
      words >> e.name >> count;
      if (count.empty() || count.size() > 12 || count.find_first_not_of("0123456789") != std::string::npos)
        return "has a PLY element '" + e.name + "' with count '" + count + "'";
      e.count = std::stoull(count);
      const std::uint64_t cap = e.name == "vertex" ? kMaxMeshVertices : kMaxMeshTriangles;
      if (e.count > cap || e.count > bytes.size())
        return "claims " + count + " " + e.name + " elements in " + std::to_string(bytes.size()) + " bytes (at most " +
               std::to_string(cap) + ")";
      elements.push_back(e);
    } else if (keyword == "property") {
      if (elements.empty()) return "has a PLY property before any element";
      Property p;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type;
        const auto [count_size, count_integer] = scalar(count_type);
        const auto [item_size, item_integer] = scalar(item_type);
        if (!count_size || !item_size || !count_integer)
          return "has a PLY list of '" + count_type + " " + item_type + "'";
        p.count_size = count_size;
        p.count_integer = count_integer;
        p.size = item_size;
        p.integer = item_integer;
      } else {
        const auto [size, integer] = scalar(type);
        if (!size) return "has a PLY property of unknown type '" + type + "'";
        p.size = size;
        p.integer = integer;
      }
      words >> p.name;
      elements.back().properties.push_back(p);
    } else if (!keyword.empty()) {
      return "has the unknown PLY header line '" + line.substr(0, 40) + "'";
    }
  }
  if (format < 0) return "has no PLY format line";
  std::uint64_t vertices = 0, faces = 0;
  for (const Element& e : elements) {
    std::string names;
    int lists = 0;
    for (const Property& p : e.properties) {
      names += " " + p.name;
      lists += p.count_size > 0;
    }
    if (e.name == "vertex") {
      vertices = e.count;
      if (names.find(" x") == std::string::npos || names.find(" y") == std::string::npos ||
          names.find(" z") == std::string::npos)
        return "has vertices without x, y and z";
    }
    if (e.name == "face") {
      faces = e.count;
      if (lists != 1) return "has faces without exactly one list of vertex indices";
    }
  }
  // Without them assimp hangs on what follows the header (found by fuzz_scene under libFuzzer).
  if (vertices == 0 || faces == 0) return "declares no vertices or no faces";
  Values values(bytes, body + 1, format);
  for (const Element& e : elements) {
    for (std::uint64_t i = 0; i < e.count; ++i) {
      for (const Property& p : e.properties) {
        double v = 0;
        const std::string where = e.name + " " + std::to_string(i) + "'s " + p.name;
        if (!p.count_size) {
          if (!values.next(p.size, p.integer, v)) return "ends, or is not a number, at " + where;
          continue;
        }
        if (!values.next(p.count_size, true, v)) return "ends, or is not a count, at " + where;
        const bool face = e.name == "face";
        if (v < 0 || v > 1000 || (face && v < 3))
          return "has " + std::to_string(static_cast<long long>(v)) + " items in " + where +
                 (face ? " (a face needs 3 to 1,000 vertices)" : " (at most 1,000)");
        for (int k = 0; k < static_cast<int>(v); ++k) {
          double item = 0;
          if (!values.next(p.size, p.integer, item)) return "ends, or is not a number, in " + where;
          if (face && (item < 0 || item >= static_cast<double>(vertices)))
            return "has a face " + std::to_string(i) + " naming vertex " +
                   std::to_string(static_cast<long long>(item)) + " of " + std::to_string(vertices);
        }
      }
    }
  }
  return {};
}

}  // namespace sda
