// The farm's latest bounds, as heard on SDA_BOUND, for simulations already running: a job's
// budget is limit − (its path's cost so far + the bound on the rest), and the limit only falls
// while a plan runs, so a simulation can stop early on a bound found after it started.
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace sda {

class LiveBounds {
 public:
  // A new K-th best cost for the plan; ignored unless lower than the one known (< 0: none yet).
  void update(const std::string& plan_id, double limit);
  // The live budget of a job of that plan: limit − offset, +infinity while no limit is known.
  std::function<double()> budget(const std::string& plan_id, double offset);

 private:
  std::shared_ptr<std::atomic<double>> limit_of(const std::string& plan_id);
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<std::atomic<double>>> limits_;
};

}  // namespace sda
