// Authenticates control-plane messages with the farm key: each LCM payload is the message as
// before (so lcm-spy and lcm-logger still see an LCM type), followed by the sender's random id,
// its message counter, the time sent and an HMAC-SHA-256 over the channel and all of that. A
// receiver drops a message whose tag is wrong (a stranger, or another farm's key), whose time is
// more than a minute off, or whose counter it has seen before from that sender (a replay).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "common/farm/farm_key.h"

namespace sda {

class MessageSeal {
 public:
  static constexpr std::size_t kTailBytes = 8 + 8 + 8 + 32;
  static constexpr std::int64_t kFreshness = 60'000'000;  // [µs] either way
  static constexpr std::size_t kMaxSenders = 4096;

  explicit MessageSeal(const FarmKey& key);

  // The message with its tail; safe from any thread.
  std::vector<std::uint8_t> seal(const std::string& channel, const std::vector<std::uint8_t>& message);
  // The length of the message inside `bytes` if they are authentic and fresh, else -1 with
  // `why` set. One thread at a time.
  long open(const std::string& channel, const std::uint8_t* bytes, std::size_t size, std::string& why);
  // The tag alone, for messages read back from a log: old, and seen before, by design.
  long verify(const std::string& channel, const std::uint8_t* bytes, std::size_t size) const;

 private:
  std::array<std::uint8_t, 32> key_;
  std::uint64_t sender_;
  std::mutex counter_mutex_;
  std::uint64_t counter_ = 0;
  std::map<std::uint64_t, std::pair<std::uint64_t, std::int64_t>> last_;  // sender → counter, utime
};

}  // namespace sda
