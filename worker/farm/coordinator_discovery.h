// Which coordinator a worker works for, from the coordinators' heartbeats: the one it works for
// while it is heard, else the most recently heard one that is still alive. An endpoint ZeroMQ
// refused is never chosen again. Times are given, so that a test needs no clock.
#pragma once

#include <chrono>
#include <map>
#include <optional>
#include <set>
#include <string>

namespace sda {

class CoordinatorDiscovery {
 public:
  using Clock = std::chrono::steady_clock;
  // [s] without a heartbeat this long, a coordinator is gone.
  explicit CoordinatorDiscovery(double silence) : silence_(silence) {}

  // A coordinator's heartbeat named this work endpoint.
  void heard(const std::string& endpoint, Clock::time_point at);
  // ZeroMQ cannot connect to it ("x" is no endpoint): it is never chosen again.
  void refuse(const std::string& endpoint);
  // Where to work at `now` while working for `current` ("" for nowhere): another coordinator
  // when `current` has fallen silent and one is alive; nullopt to stay.
  std::optional<std::string> next(const std::string& current, Clock::time_point now) const;

 private:
  bool alive(const std::string& endpoint, Clock::time_point now) const;

  std::chrono::duration<double> silence_;
  std::map<std::string, Clock::time_point> heard_;  // endpoint → its last heartbeat
  std::set<std::string> refused_;
};

}  // namespace sda
