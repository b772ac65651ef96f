#include "common/farm/farm_key.h"

#include <sodium.h>
#include <zmq.h>

#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace sda {
namespace {

constexpr const char* kHeader =
    "# sdafarm farm key. Whoever holds this file can join the farm: keep it private (chmod 600).\n";

std::string hex(const std::array<std::uint8_t, 32>& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (std::uint8_t b : bytes) {
    out += digits[b >> 4];
    out += digits[b & 15];
  }
  return out;
}

constexpr const char* kParts[] = {"server_public", "server_secret", "client_public", "client_secret", "messages"};

bool all_zero(const std::uint8_t* bytes) {
  for (int i = 0; i < 32; ++i)
    if (bytes[i]) return false;
  return true;
}

std::string octal(unsigned mode) {
  char text[8];
  std::snprintf(text, sizeof text, "%03o", mode);
  return text;
}

void curve_pair(std::string& public_key, std::string& secret_key) {
  char pub[41], sec[41];
  if (zmq_curve_keypair(pub, sec) != 0) throw std::runtime_error("this libzmq cannot make CURVE keys");
  public_key = pub;
  secret_key = sec;
}

}  // namespace

FarmKey generate_farm_key() {
  if (sodium_init() < 0) throw std::runtime_error("libsodium could not be initialised");
  FarmKey key;
  curve_pair(key.server_public, key.server_secret);
  curve_pair(key.client_public, key.client_secret);
  randombytes_buf(key.message_key.data(), key.message_key.size());
  return key;
}

std::string to_text(const FarmKey& key) {
  return std::string(kHeader) + "server_public " + key.server_public + "\nserver_secret " + key.server_secret +
         "\nclient_public " + key.client_public + "\nclient_secret " + key.client_secret + "\nmessages " +
         hex(key.message_key) + "\n";
}

FarmKey parse_farm_key(const std::string& text, const std::string& source) {
  FarmKey key;
  std::istringstream lines(text);
  std::string line;
  std::map<std::string, int> line_of;  // part → the line that gave it: every part once
  for (int number = 1; std::getline(lines, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string name, value, extra;
    words >> name >> value >> extra;
    const auto fail = [&](const std::string& why) {
      return std::runtime_error("farm key " + source + ":" + std::to_string(number) + ": " + why);
    };
    if (!extra.empty()) throw fail("one name and one value per line");
    std::string* curve = name == "server_public"   ? &key.server_public
                         : name == "server_secret" ? &key.server_secret
                         : name == "client_public" ? &key.client_public
                         : name == "client_secret" ? &key.client_secret
                                                   : nullptr;
    if (!curve && name != "messages") throw fail("unknown name '" + name + "'");
    if (const auto seen = line_of.find(name); seen != line_of.end())
      throw fail(name + " given twice (first on line " + std::to_string(seen->second) + ")");
    line_of[name] = number;
    if (curve) {
      std::uint8_t decoded[32];
      if (value.size() != 40 || !zmq_z85_decode(decoded, value.c_str()))
        throw fail(name + " must be a 40-character Z85 CURVE key");
      if (all_zero(decoded)) throw fail(name + " is all zeros: not a key (make one with `sda farm keygen -o FILE`)");
      *curve = value;
    } else {
      if (value.size() != 64 || value.find_first_not_of("0123456789abcdef") != std::string::npos)
        throw fail("messages must be 64 lowercase hex digits");
      for (std::size_t i = 0; i < 32; ++i)
        key.message_key[i] = static_cast<std::uint8_t>(std::stoi(value.substr(2 * i, 2), nullptr, 16));
      if (all_zero(key.message_key.data()))
        throw fail("messages is all zeros: anyone could seal with it (make a key with `sda farm keygen -o FILE`)");
    }
  }
  std::string missing;
  for (const char* part : kParts)
    if (!line_of.count(part)) missing += std::string(missing.empty() ? "" : ", ") + part;
  if (!missing.empty())
    throw std::runtime_error("farm key " + source + ": " + missing +
                             " missing (a key has server_public, server_secret, client_public, client_secret and "
                             "messages, once each: make one with `sda farm keygen -o FILE`)");
  return key;
}

FarmKey read_farm_key_file(const std::string& file) {
  if (file.empty()) throw std::runtime_error("--farm-key is empty: give the key file, or leave the flag out");
  struct stat info {};
  if (stat(file.c_str(), &info) != 0) throw std::runtime_error("farm key " + file + ": cannot be read");
  if (!S_ISREG(info.st_mode)) throw std::runtime_error("farm key " + file + ": not a regular file");
  if (info.st_mode & 077)
    throw std::runtime_error("farm key " + file + ": readable or writable by others (mode " +
                             octal(info.st_mode & 0777) + "); whoever reads it can join the farm: chmod 600 " + file);
  if (info.st_size > static_cast<off_t>(kMaxKeyFileBytes))
    throw std::runtime_error("farm key " + file + ": " + std::to_string(info.st_size) + " bytes, more than a key's " +
                             std::to_string(kMaxKeyFileBytes));
  std::ifstream in(file, std::ios::binary);
  std::string text(kMaxKeyFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw std::runtime_error("farm key " + file + ": cannot be read");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxKeyFileBytes)  // it grew since stat()
    throw std::runtime_error("farm key " + file + ": more than a key's " + std::to_string(kMaxKeyFileBytes) + " bytes");
  return parse_farm_key(text, file);
}

std::optional<FarmKey> farm_key_from(const std::optional<std::string>& file) {
  if (file) return read_farm_key_file(*file);
  const char* text = std::getenv("SDA_FARM_KEY");
  if (!text) return std::nullopt;
  if (!*text) throw std::runtime_error("$SDA_FARM_KEY is set but empty: give it the key's text, or unset it");
  if (std::strlen(text) > kMaxKeyFileBytes)
    throw std::runtime_error("$SDA_FARM_KEY: more than a key's " + std::to_string(kMaxKeyFileBytes) + " bytes");
  return parse_farm_key(text, "$SDA_FARM_KEY");
}

}  // namespace sda
