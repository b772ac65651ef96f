#include "common/farm/lcm_bus.h"

#include <pthread.h>

#include <csignal>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace sda {

LcmBus::LcmBus(const std::string& url) : url_(url), lcm_(url) {
  if (url.empty()) throw std::runtime_error("an LCM URL is required (e.g. udpm://239.255.76.67:7667?ttl=0)");
  if (!lcm_.good())
    throw std::runtime_error("cannot open LCM at " + url +
                             " (for udpm:// the host needs a multicast route: ip route add 224.0.0.0/4 dev lo)");
  if (const char* drop = std::getenv("SDA_TEST_LCM_DROP"); drop && *drop) {
    char* end = nullptr;
    drop_rate_ = std::strtod(drop, &end);
    if (*end != '\0' || !(drop_rate_ >= 0 && drop_rate_ < 1))
      throw std::runtime_error(std::string("SDA_TEST_LCM_DROP must be a fraction in [0, 1), not '") + drop + "'");
    const char* seed = std::getenv("SDA_TEST_LCM_DROP_SEED");
    drop_random_ = SeededRandom(seed ? std::strtoull(seed, nullptr, 10) : 1);
  }
  reader_ = std::thread([this] { read_until_stopped(); });
}

LcmBus::~LcmBus() {
  stop_ = true;
  reader_.join();
}

void LcmBus::read_until_stopped() {
  // Signals are for the program's own threads: SIGINT must interrupt its waits, not this one's.
  sigset_t all;
  sigfillset(&all);
  pthread_sigmask(SIG_SETMASK, &all, nullptr);
  while (!stop_) lcm_.handleTimeout(50);
}

void LcmBus::add_subscription(const std::string& channel,
                              std::function<void(const std::vector<std::uint8_t>&)> deliver) {
  auto holder = std::make_unique<Holder>();
  holder->deliver = std::move(deliver);
  add_holder(channel, std::move(holder));
}

void LcmBus::count_every_channel(std::function<void(const std::string& channel, std::size_t bytes)> seen) {
  auto holder = std::make_unique<Holder>();
  holder->seen = std::move(seen);
  add_holder(".*", std::move(holder));
}

void LcmBus::add_holder(const std::string& channel, std::unique_ptr<Holder> holder) {
  holder->bus = this;
  lcm::Subscription* sub = lcm_.subscribe(channel, &Holder::on_message, holder.get());
  if (!sub) throw std::runtime_error("LCM refused a subscription to '" + channel + "' on " + url_);
  sub->setQueueCapacity(0);  // the reader thread keeps LCM's queue short; the inbox is the bound
  holders_.push_back(std::move(holder));
}

void LcmBus::arrived(Holder* holder, const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  const auto size = static_cast<std::size_t>(rbuf->data_size);
  Arrival a{holder, {}, size, {}};
  if (holder->seen)
    a.channel = channel;
  else
    a.bytes.assign(static_cast<const std::uint8_t*>(rbuf->data), static_cast<const std::uint8_t*>(rbuf->data) + size);
  const std::size_t cost = a.bytes.size() + a.channel.size();
  {
    std::lock_guard<std::mutex> lock(inbox_mutex_);
    if (inbox_.size() >= kInboxMessages || inbox_bytes_ + cost > kInboxBytes) {
      ++overflowed_;
      return;
    }
    inbox_bytes_ += cost;
    inbox_.push_back(std::move(a));
  }
  inbox_ready_.notify_one();
}

bool LcmBus::handle(int timeout_ms) {
  std::deque<Arrival> batch;
  {
    std::unique_lock<std::mutex> lock(inbox_mutex_);
    inbox_ready_.wait_for(lock, std::chrono::milliseconds(std::max(0, timeout_ms)), [&] { return !inbox_.empty(); });
    while (!inbox_.empty() && batch.size() < kHandledPerCall) {
      inbox_bytes_ -= inbox_.front().bytes.size() + inbox_.front().channel.size();
      batch.push_back(std::move(inbox_.front()));
      inbox_.pop_front();
    }
  }
  for (const Arrival& a : batch) {
    if (a.holder->seen) {
      a.holder->seen(a.channel, a.size);
      continue;
    }
    if (drop_rate_ > 0 && drop_random_.uniform() < drop_rate_) {
      ++dropped_;
      continue;
    }
    a.holder->deliver(a.bytes);
  }
  return !batch.empty();
}

long LcmBus::unauthenticated() const {
  long total = 0;
  for (const auto& n : refused_) total += n;
  return total;
}

std::string LcmBus::refusals_text() const {
  std::string text;
  for (int r = 1; r < kSealRefusals; ++r) {
    const auto why = static_cast<SealRefusal>(r);
    if (const long n = refused(why))
      text += (text.empty() ? "" : ", ") + std::to_string(n) + " " + std::string(to_string(why));
  }
  return text;
}

}  // namespace sda
