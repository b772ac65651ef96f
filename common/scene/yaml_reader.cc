#include "common/scene/yaml_reader.h"

#include <cmath>

namespace sda {

std::string join_path(const std::string& path, const std::string& field) {
  return path.empty() ? field : path + "." + field;
}

void YamlReader::problem(const YAML::Node& at, const std::string& key, const std::string& message) {
  const YAML::Mark mark = at.Mark();
  problems_.push_back({file_, mark.is_null() ? 0 : mark.line + 1, key, message});
}

void YamlReader::problem(const std::string& key, const std::string& message) {
  problems_.push_back({file_, 0, key, message});
}

bool YamlReader::expect_map(const YAML::Node& node, const std::string& path,
                            std::initializer_list<const char*> allowed) {
  if (!node.IsMap()) {
    problem(node, path, "must be a map of keys");
    return false;
  }
  for (const auto& entry : node) {
    const std::string key = entry.first.Scalar();
    bool known = false;
    std::string names;
    for (const char* a : allowed) {
      known = known || key == a;
      names += (names.empty() ? "" : ", ") + std::string(a);
    }
    if (!known) problem(entry.first, join_path(path, key), "unknown key (expected one of: " + names + ")");
  }
  return true;
}

bool YamlReader::expect_sequence(const YAML::Node& node, const std::string& path) {
  if (node.IsSequence()) return true;
  problem(node, path, "must be a list");
  return false;
}

std::optional<double> YamlReader::scalar_number(const YAML::Node& node, const std::string& path) {
  double value = 0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value)) {
    problem(node, path, "must be a number");
    return std::nullopt;
  }
  if (!std::isfinite(value)) {
    problem(node, path, "must be finite (got " + node.Scalar() + ")");
    return std::nullopt;
  }
  return value;
}

std::optional<double> YamlReader::number(const YAML::Node& map, const char* field, const std::string& path,
                                         bool required) {
  const YAML::Node node = map[field];
  if (!node) {
    if (required) problem(map, join_path(path, field), "missing (a number is required)");
    return std::nullopt;
  }
  return scalar_number(node, join_path(path, field));
}

std::optional<double> YamlReader::positive(const YAML::Node& map, const char* field, const std::string& path,
                                           bool required) {
  auto value = number(map, field, path, required);
  if (value && *value <= 0) {
    problem(map[field], join_path(path, field), "must be positive (got " + map[field].Scalar() + ")");
    return std::nullopt;
  }
  return value;
}

std::optional<std::string> YamlReader::text(const YAML::Node& map, const char* field, const std::string& path,
                                            bool required) {
  const YAML::Node node = map[field];
  if (!node) {
    if (required) problem(map, join_path(path, field), "missing (a string is required)");
    return std::nullopt;
  }
  if (!node.IsScalar() || node.Scalar().empty()) {
    problem(node, join_path(path, field), "must be a non-empty string");
    return std::nullopt;
  }
  return node.Scalar();
}

std::optional<std::vector<double>> YamlReader::numbers(const YAML::Node& map, const char* field,
                                                       const std::string& path, std::size_t n, bool required) {
  const YAML::Node node = map[field];
  const std::string key = join_path(path, field);
  if (!node) {
    if (required) problem(map, key, "missing (a list of " + std::to_string(n) + " numbers is required)");
    return std::nullopt;
  }
  if (!node.IsSequence() || node.size() != n) {
    problem(node, key, "must be a list of " + std::to_string(n) + " numbers");
    return std::nullopt;
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < n; ++i) {
    auto v = scalar_number(node[i], key + "[" + std::to_string(i) + "]");
    if (!v) return std::nullopt;
    values.push_back(*v);
  }
  return values;
}

std::optional<Eigen::Vector3d> YamlReader::vec3(const YAML::Node& map, const char* field, const std::string& path,
                                                bool required) {
  auto v = numbers(map, field, path, 3, required);
  if (!v) return std::nullopt;
  return Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
}

std::optional<double> YamlReader::in_range(const YAML::Node& map, const char* field, const std::string& path,
                                           const Range& range, bool required) {
  auto value = number(map, field, path, required);
  if (value && !(*value >= range.min && *value <= range.max)) {
    problem(map[field], join_path(path, field), "must be in " + describe(range) + " (got " + map[field].Scalar() + ")");
    return std::nullopt;
  }
  return value;
}

std::optional<Eigen::Vector3d> YamlReader::vec3_in(const YAML::Node& map, const char* field, const std::string& path,
                                                   const Range& range, bool required) {
  auto v = vec3(map, field, path, required);
  if (!v) return std::nullopt;
  for (int i = 0; i < 3; ++i)
    if (!((*v)[i] >= range.min && (*v)[i] <= range.max)) {
      problem(map[field][i], join_path(path, field) + "[" + std::to_string(i) + "]",
              "must be in " + describe(range) + " (got " + map[field][i].Scalar() + ")");
      return std::nullopt;
    }
  return v;
}

}  // namespace sda
