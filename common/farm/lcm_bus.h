// The farm's control plane: typed publish and subscribe over LCM, one instance per process.
// - The URL is always explicit: nothing falls back to LCM's multicast default.
// - Subscriptions get unbounded queues (LCM's default of 30 loses bursts, docs/farm.md).
// - Messages are decoded by common/farm/wire.h's decode(): a malformed one is counted, never acted on.
// - publish() may be called from any thread; handlers run on the thread calling handle().
// - With a farm key (authenticate_with), every message is sealed and only authentic, fresh,
//   first-seen messages reach a handler; the rest are counted as unauthenticated.
#pragma once

#include <atomic>
#include <functional>
#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <mutex>
#include <string>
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
  // Throws std::runtime_error when the URL cannot be opened (e.g. udpm:// without a multicast route).
  explicit LcmBus(const std::string& url);

  // From now on, seal what is published and open what is received with `key`.
  void authenticate_with(const FarmKey& key) { seal_ = std::make_unique<MessageSeal>(key); }

  template <class Message>
  void publish(const std::string& channel, const Message& message) {
    publish_bytes(channel, seal_ ? seal_->seal(channel, encode(message)) : encode(message));
  }

  // Bytes as they are, well-formed or not: what a log replays, or what a test's attacker sends.
  void publish_bytes(const std::string& channel, const std::vector<std::uint8_t>& bytes) {
    std::lock_guard<std::mutex> lock(publish_mutex_);
    lcm_.publish(channel, bytes.data(), static_cast<unsigned>(bytes.size()));
  }

  template <class Message>
  void subscribe(const std::string& channel, std::function<void(const Message&)> handler) {
    auto holder = std::make_unique<Holder>();
    holder->deliver = [this, handler, channel](const lcm::ReceiveBuffer* rbuf) {
      if (drop_rate_ > 0 && drop_random_.uniform() < drop_rate_) {
        ++dropped_;
        return;
      }
      const auto* bytes = static_cast<const std::uint8_t*>(rbuf->data);
      long size = rbuf->data_size;
      if (seal_) {
        std::string why;
        size = seal_->open(channel, bytes, static_cast<std::size_t>(rbuf->data_size), why);
        if (size < 0) {
          ++unauthenticated_;
          return;
        }
      }
      try {
        handler(decode<Message>(bytes, static_cast<std::size_t>(size), channel.c_str()));
      } catch (const WireError&) {
        ++malformed_;
      }
    };
    lcm::Subscription* sub = lcm_.subscribe(channel, &Holder::on_message, holder.get());
    sub->setQueueCapacity(0);
    holders_.push_back(std::move(holder));
  }

  // Calls `seen(channel, bytes)` for every message on every channel, authentic or not, before
  // any check: what `sda farm status` counts as message rates.
  void count_every_channel(std::function<void(const std::string& channel, std::size_t bytes)> seen) {
    auto holder = std::make_unique<RawHolder>();
    holder->seen = std::move(seen);
    lcm::Subscription* sub = lcm_.subscribe(".*", &RawHolder::on_message, holder.get());
    sub->setQueueCapacity(0);
    raw_holders_.push_back(std::move(holder));
  }

  // Runs handlers for what has arrived, waiting up to `timeout_ms`; returns false on timeout.
  bool handle(int timeout_ms) { return lcm_.handleTimeout(timeout_ms) > 0; }
  long malformed() const { return malformed_; }
  // Messages without this farm key's valid, fresh, first-seen tag (0 without a key).
  long unauthenticated() const { return unauthenticated_; }
  // Received messages thrown away by the test-only loss knob (SDA_TEST_LCM_DROP).
  long dropped() const { return dropped_; }
  const std::string& url() const { return url_; }

 private:
  // LCM 1.3 subscribes member functions only: one holder per subscription carries the handler.
  struct Holder {
    std::function<void(const lcm::ReceiveBuffer*)> deliver;
    void on_message(const lcm::ReceiveBuffer* rbuf, const std::string&) { deliver(rbuf); }
  };

  struct RawHolder {
    std::function<void(const std::string&, std::size_t)> seen;
    void on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
      seen(channel, static_cast<std::size_t>(rbuf->data_size));
    }
  };

  std::string url_;
  lcm::LCM lcm_;
  std::vector<std::unique_ptr<Holder>> holders_;
  std::vector<std::unique_ptr<RawHolder>> raw_holders_;
  std::mutex publish_mutex_;
  std::atomic<long> malformed_{0}, unauthenticated_{0};
  std::unique_ptr<MessageSeal> seal_;
  // Test-only: SDA_TEST_LCM_DROP=0.2 drops 20 % of received messages, as a lossy network would,
  // chosen by a stream seeded with SDA_TEST_LCM_DROP_SEED (default 1).
  double drop_rate_ = 0;
  SeededRandom drop_random_{1};
  std::atomic<long> dropped_{0};
};

}  // namespace sda
