#include "common/farm/message_seal.h"

#include <sodium.h>

#include <chrono>
#include <cstring>
#include <stdexcept>

namespace sda {
namespace {

std::int64_t now_us() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

void put64(std::uint8_t* at, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) at[i] = static_cast<std::uint8_t>(v >> (56 - 8 * i));
}
std::uint64_t get64(const std::uint8_t* at) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | at[i];
  return v;
}

// HMAC-SHA-256 over the channel's name (with its length, so that names and bodies cannot trade
// bytes) and `size` bytes of message and tail fields.
void tag(const std::array<std::uint8_t, 32>& key, const std::string& channel, const std::uint8_t* bytes,
         std::size_t size, std::uint8_t out[32]) {
  crypto_auth_hmacsha256_state state;
  crypto_auth_hmacsha256_init(&state, key.data(), key.size());
  std::uint8_t length[8];
  put64(length, channel.size());
  crypto_auth_hmacsha256_update(&state, length, sizeof length);
  crypto_auth_hmacsha256_update(&state, reinterpret_cast<const unsigned char*>(channel.data()), channel.size());
  crypto_auth_hmacsha256_update(&state, bytes, size);
  crypto_auth_hmacsha256_final(&state, out);
}

}  // namespace

std::string_view to_string(SealRefusal refusal) {
  switch (refusal) {
    case SealRefusal::none:
      return "authentic";
    case SealRefusal::untagged:
      return "too short to carry a farm key's tag";
    case SealRefusal::wrong_key:
      return "its tag is not this farm key's";
    case SealRefusal::stale:
      return "sent more than a minute from now";
    case SealRefusal::replayed:
      return "a replay";
    case SealRefusal::before_start:
      return "sent before this receiver started, by a sender it had not heard: a capture re-sent";
    case SealRefusal::too_many_senders:
      return "one sender too many";
  }
  return "unknown";
}

std::string_view key_of(SealRefusal refusal) {
  constexpr std::string_view keys[kSealRefusals] = {"none",     "untagged",     "wrong_key",       "stale",
                                                    "replayed", "before_start", "too_many_senders"};
  return keys[static_cast<int>(refusal)];
}

MessageSeal::MessageSeal(const FarmKey& key, Clock clock)
    : key_(key.message_key), clock_(clock ? std::move(clock) : Clock(now_us)), started_(clock_()) {
  if (sodium_init() < 0) throw std::runtime_error("libsodium could not be initialised");
  randombytes_buf(&sender_, sizeof sender_);
}

std::vector<std::uint8_t> MessageSeal::seal(const std::string& channel, const std::vector<std::uint8_t>& message) {
  std::vector<std::uint8_t> out(message);
  out.resize(message.size() + kTailBytes);
  std::uint8_t* tail = out.data() + message.size();
  put64(tail, sender_);
  {
    std::lock_guard<std::mutex> lock(counter_mutex_);
    put64(tail + 8, ++counter_);
  }
  put64(tail + 16, static_cast<std::uint64_t>(clock_()));
  tag(key_, channel, out.data(), message.size() + 24, tail + 24);
  return out;
}

long MessageSeal::verify(const std::string& channel, const std::uint8_t* bytes, std::size_t size) const {
  if (size < kTailBytes) return -1;
  const std::size_t body = size - kTailBytes;
  std::uint8_t expected[32];
  tag(key_, channel, bytes, body + 24, expected);
  return sodium_memcmp(expected, bytes + body + 24, 32) == 0 ? static_cast<long>(body) : -1;
}

long MessageSeal::open(const std::string& channel, const std::uint8_t* bytes, std::size_t size, SealRefusal& why) {
  return check(channel, bytes, size, true, why);
}

long MessageSeal::open_logged(const std::string& channel, const std::uint8_t* bytes, std::size_t size,
                              SealRefusal& why) {
  return check(channel, bytes, size, false, why);
}

long MessageSeal::check(const std::string& channel, const std::uint8_t* bytes, std::size_t size, bool live,
                        SealRefusal& why) {
  why = SealRefusal::none;
  if (verify(channel, bytes, size) < 0) {
    why = size < kTailBytes ? SealRefusal::untagged : SealRefusal::wrong_key;
    return -1;
  }
  const std::size_t body = size - kTailBytes;
  const std::uint64_t sender = get64(bytes + body), counter = get64(bytes + body + 8);
  const auto sent = static_cast<std::int64_t>(get64(bytes + body + 16));
  const std::int64_t now = live ? clock_() : sent;
  if (sent < now - kFreshness || sent > now + kFreshness) {
    why = SealRefusal::stale;
    return -1;
  }
  auto it = last_.find(sender);
  if (it != last_.end() && counter <= it->second.first) {
    why = SealRefusal::replayed;
    return -1;
  }
  // A sender heard for the first time must speak after this receiver started: what it said
  // before, this receiver cannot tell from a capture.
  if (live && it == last_.end() && sent < started_) {
    why = SealRefusal::before_start;
    return -1;
  }
  if (it == last_.end() && last_.size() >= kMaxSenders) {
    for (auto e = last_.begin(); e != last_.end();)  // senders silent past the window are safe to forget
      e = e->second.second < now - kFreshness ? last_.erase(e) : std::next(e);
    if (last_.size() >= kMaxSenders) {
      why = SealRefusal::too_many_senders;
      return -1;
    }
  }
  last_[sender] = {counter, sent};
  return static_cast<long>(body);
}

}  // namespace sda
