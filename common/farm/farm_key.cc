#include "common/farm/farm_key.h"

#include <sodium.h>
#include <zmq.h>

#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "common/util/text_file.h"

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
  int seen = 0;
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
    if (curve) {
      std::uint8_t decoded[32];
      if (value.size() != 40 || !zmq_z85_decode(decoded, value.c_str()))
        throw fail(name + " must be a 40-character Z85 CURVE key");
      *curve = value;
    } else if (name == "messages") {
      if (value.size() != 64 || value.find_first_not_of("0123456789abcdef") != std::string::npos)
        throw fail("messages must be 64 lowercase hex digits");
      for (std::size_t i = 0; i < 32; ++i)
        key.message_key[i] = static_cast<std::uint8_t>(std::stoi(value.substr(2 * i, 2), nullptr, 16));
    } else {
      throw fail("unknown name '" + name + "'");
    }
    ++seen;
  }
  if (key.server_public.empty() || key.server_secret.empty() || key.client_public.empty() ||
      key.client_secret.empty() || seen != 5)
    throw std::runtime_error("farm key " + source +
                             ": needs server_public, server_secret, client_public, client_secret and messages, "
                             "once each (make one with `sda farm keygen -o FILE`)");
  return key;
}

std::optional<FarmKey> farm_key_from(const std::string& file) {
  if (!file.empty()) return parse_farm_key(read_text_file(file), file);
  if (const char* text = std::getenv("SDA_FARM_KEY"); text && *text) return parse_farm_key(text, "$SDA_FARM_KEY");
  return std::nullopt;
}

}  // namespace sda
