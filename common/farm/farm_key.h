// A farm's shared secret (docs/security.md): the CURVE keys of its ZeroMQ work plane and the key
// that authenticates every LCM message. Whoever holds the file can join the farm, and nobody
// else can: `sda farm keygen -o farm.key` makes one; `--farm-key FILE` or $SDA_FARM_KEY (the
// file's text) hands it to sda-coordinator and sda-worker.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace sda {

struct FarmKey {
  // CURVE keys, Z85 text (40 characters): the coordinator's pair, and the one pair every worker
  // of the farm uses, the only client key the coordinator accepts.
  std::string server_public, server_secret, client_public, client_secret;
  std::array<std::uint8_t, 32> message_key{};  // HMAC-SHA-256 key of the control plane
};

// A fresh key from the system's random source.
FarmKey generate_farm_key();
std::string to_text(const FarmKey& key);
// A key file is small: a larger one (or /dev/zero) is refused before it is read.
inline constexpr std::size_t kMaxKeyFileBytes = 4096;

// Fails closed: every part present exactly once, none all zeros. Throws std::runtime_error
// naming `source`, the line and the part.
FarmKey parse_farm_key(const std::string& text, const std::string& source);
// Also refuses a file that others may read or write (mode & 077: they could join the farm),
// one that is not a regular file, and one over kMaxKeyFileBytes.
FarmKey read_farm_key_file(const std::string& file);
// `--farm-key FILE` if given (an empty FILE is an error), else $SDA_FARM_KEY (set but empty is
// an error), else none.
std::optional<FarmKey> farm_key_from(const std::optional<std::string>& file);

}  // namespace sda
