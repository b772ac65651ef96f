// The farm's control plane: typed publish and subscribe over LCM, one instance per process.
// - The URL is always explicit: nothing falls back to LCM's multicast default.
// - Memory is bounded: a reader thread of the bus's own takes every message off LCM as it
//   arrives (LCM's queues stay near empty, so its default of 30 loses no burst) into one inbox
//   of at most kInboxMessages and kInboxBytes; what does not fit is dropped and counted
//   (overflowed()). A flood costs messages, never memory (docs/security.md).
// - Messages are decoded by common/farm/wire.h's decode(): a malformed one is counted, never acted on.
// - publish() may be called from any thread; handlers run on the thread calling handle().
// - With a farm key (authenticate_with), every message is sealed and only authentic, fresh,
//   first-seen messages reach a handler; the rest are counted by reason (refused()).
#pragma once

#include <array>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "common/farm/message_seal.h"
#include "common/farm/wire.h"
#include "common/search/seeded_random.h"

namespace sda {

// Channels of the control plane.
inline constexpr const char* kHeartbeatChannel = "SDA_HEARTBEAT";
inline constexpr const char* kBoundChannel = "SDA_BOUND";
inline constexpr const char* kCacheChannel = "SDA_CACHE";
inline constexpr const char* kProgressChannel = "SDA_PROGRESS";
inline constexpr const char* kPlanChannel = "SDA_PLAN";

class LcmBus {
 public:
  // What the inbox holds at most between two handle() calls.
  static constexpr std::size_t kInboxMessages = 20000;
  static constexpr std::size_t kInboxBytes = 16u << 20;
  // Messages handled by one handle() call at most, so that a flood cannot keep its caller
  // from its other work.
  static constexpr std::size_t kHandledPerCall = 1000;

  // Throws std::runtime_error when the URL cannot be opened (e.g. udpm:// without a multicast route).
  explicit LcmBus(const std::string& url);
  ~LcmBus();
  LcmBus(const LcmBus&) = delete;
  LcmBus& operator=(const LcmBus&) = delete;

  // From now on, seal what is published and open what is received with `key`. Before the
  // first publish() and handle(): the seal is not swapped under them. `from_log`: what arrives
  // is a log played back (lcm-logplayer), old by design, so each message is opened as a logged
  // one: its tag and each sender's counters in order, not the wall clock.
  void authenticate_with(const FarmKey& key, bool from_log = false) {
    seal_ = std::make_unique<MessageSeal>(key);
    from_log_ = from_log;
  }

  template <class Message>
  void publish(const std::string& channel, const Message& message) {
    publish_bytes(channel, seal_ ? seal_->seal(channel, encode(message)) : encode(message));  // seal(): any thread
  }

  // Bytes as they are, well-formed or not: what a log replays, or what a test's attacker sends.
  void publish_bytes(const std::string& channel, const std::vector<std::uint8_t>& bytes) {
    std::lock_guard<std::mutex> lock(publish_mutex_);
    lcm_.publish(channel, bytes.data(), static_cast<unsigned>(bytes.size()));
  }

  template <class Message>
  void subscribe(const std::string& channel, std::function<void(const Message&)> handler) {
    add_subscription(channel, [this, handler, channel](const std::vector<std::uint8_t>& data) {
      const std::uint8_t* bytes = data.data();
      long size = static_cast<long>(data.size());
      if (seal_) {
        SealRefusal why = SealRefusal::none;
        size = from_log_ ? seal_->open_logged(channel, bytes, data.size(), why)
                         : seal_->open(channel, bytes, data.size(), why);
        if (size < 0) {
          ++refused_[static_cast<int>(why)];
          return;
        }
      }
      try {
        handler(decode<Message>(bytes, static_cast<std::size_t>(size), channel.c_str()));
      } catch (const WireError&) {
        ++malformed_;
      }
    });
  }

  // Calls `seen(channel, bytes)` for every message on every channel, authentic or not, before
  // any check: what `sda farm status` counts as message rates. On the thread calling handle().
  void count_every_channel(std::function<void(const std::string& channel, std::size_t bytes)> seen);

  // Runs handlers for what has arrived (up to kHandledPerCall messages), waiting up to
  // `timeout_ms` for the first; returns false when nothing arrived.
  bool handle(int timeout_ms);
  long malformed() const { return malformed_; }
  // Messages without this farm key's valid, fresh, first-seen tag (0 without a key), in all
  // and by reason.
  long unauthenticated() const;
  long refused(SealRefusal why) const { return refused_[static_cast<int>(why)]; }
  // Each reason with its count, for people: "68 sent more than a minute from now, 2 a replay";
  // "" when nothing was refused.
  std::string refusals_text() const;
  // Messages dropped because the inbox was full: a flood, or a caller that stopped handling.
  long overflowed() const { return overflowed_; }
  // Received messages thrown away by the test-only loss knob (SDA_TEST_LCM_DROP).
  long dropped() const { return dropped_; }
  const std::string& url() const { return url_; }

 private:
  // LCM 1.3 subscribes member functions only: one holder per subscription takes its messages
  // into the inbox on the reader thread; handle() runs `deliver` on the caller's.
  struct Holder {
    LcmBus* bus = nullptr;
    std::function<void(const std::vector<std::uint8_t>&)> deliver;  // a channel's subscription
    std::function<void(const std::string&, std::size_t)> seen;      // or count_every_channel
    void on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel) { bus->arrived(this, rbuf, channel); }
  };
  struct Arrival {
    Holder* holder;
    std::string channel;              // for `seen` only
    std::size_t size;                 // bytes on the wire
    std::vector<std::uint8_t> bytes;  // for `deliver` only
  };

  void add_subscription(const std::string& channel, std::function<void(const std::vector<std::uint8_t>&)> deliver);
  // Subscribes `holder` to `channel` (a regular expression) and keeps it for the bus's life.
  void add_holder(const std::string& channel, std::unique_ptr<Holder> holder);
  void arrived(Holder* holder, const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void read_until_stopped();

  std::string url_;
  lcm::LCM lcm_;
  std::vector<std::unique_ptr<Holder>> holders_;
  std::mutex publish_mutex_;
  std::unique_ptr<MessageSeal> seal_;
  bool from_log_ = false;  // authenticate_with()
  std::atomic<long> malformed_{0};
  std::array<std::atomic<long>, kSealRefusals> refused_{};
  // The inbox, filled by the reader thread.
  std::mutex inbox_mutex_;
  std::condition_variable inbox_ready_;
  std::deque<Arrival> inbox_;
  std::size_t inbox_bytes_ = 0;
  std::atomic<long> overflowed_{0};
  // Test-only: SDA_TEST_LCM_DROP=0.2 drops 20 % of received messages, as a lossy network would,
  // chosen by a stream seeded with SDA_TEST_LCM_DROP_SEED (default 1).
  double drop_rate_ = 0;
  SeededRandom drop_random_{1};
  std::atomic<long> dropped_{0};
  std::atomic<bool> stop_{false};
  std::thread reader_;  // last: starts once everything it uses exists
};

}  // namespace sda
