// Authenticates control-plane messages with the farm key: each LCM payload is the message as
// before (so lcm-spy and lcm-logger still see an LCM type), followed by the sender's random id,
// its message counter, the time sent and an HMAC-SHA-256 over the channel and all of that.
// A live receiver drops a message whose tag is wrong (a stranger, or another farm's key), whose
// time is more than a minute off, whose counter it has seen before from that sender (a replay),
// or, from a sender it has not heard yet, that was sent before the receiver started: bytes
// captured earlier and re-sent inside the minute. A log is read by its tags and the order of
// each sender's counters only: it is old by design (docs/security.md).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "common/farm/farm_key.h"

namespace sda {

// Why a sealed message was refused; `none` when it was not.
enum class SealRefusal { none, untagged, wrong_key, stale, replayed, before_start, too_many_senders };
inline constexpr int kSealRefusals = 7;

// "too short to carry a farm key's tag", "a replay", … for people.
std::string_view to_string(SealRefusal refusal);
// "untagged", "replayed", … for reports.
std::string_view key_of(SealRefusal refusal);

class MessageSeal {
 public:
  static constexpr std::size_t kTailBytes = 8 + 8 + 8 + 32;
  static constexpr std::int64_t kFreshness = 60'000'000;  // [µs] either way
  static constexpr std::size_t kMaxSenders = 4096;
  using Clock = std::function<std::int64_t()>;  // [µs] since the epoch

  // `clock` is the wall clock by default; tests give their own.
  explicit MessageSeal(const FarmKey& key, Clock clock = {});

  // The message with its tail; safe from any thread.
  std::vector<std::uint8_t> seal(const std::string& channel, const std::vector<std::uint8_t>& message);
  // The length of the message inside `bytes` if they are authentic, fresh and new, else -1 with
  // `why` set. One thread at a time.
  long open(const std::string& channel, const std::uint8_t* bytes, std::size_t size, SealRefusal& why);
  // The same for a message read back from a log, in the log's order: the tag, and each sender's
  // counters rising; not the wall clock. One thread at a time.
  long open_logged(const std::string& channel, const std::uint8_t* bytes, std::size_t size, SealRefusal& why);
  // The tag alone.
  long verify(const std::string& channel, const std::uint8_t* bytes, std::size_t size) const;

 private:
  long check(const std::string& channel, const std::uint8_t* bytes, std::size_t size, bool live, SealRefusal& why);

  std::array<std::uint8_t, 32> key_;
  Clock clock_;
  std::int64_t started_;  // [µs] when this receiver started listening
  std::uint64_t sender_;
  std::mutex counter_mutex_;
  std::uint64_t counter_ = 0;
  std::map<std::uint64_t, std::pair<std::uint64_t, std::int64_t>> last_;  // sender → counter, utime
};

}  // namespace sda
