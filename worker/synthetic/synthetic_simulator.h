// A synthetic simulator, for tests of the search and for benchmarks of the farm: each outcome
// is a deterministic pseudo-random function of (configuration, active object, seed), optionally
// after a fixed delay standing in for simulation time. There is no physics in it.
// - With probability failure_rate a step fails (active_moved, out_of_workspace, planning_failure).
//   With finite drops (Job::drops) an out_of_workspace step is ok instead, and one or two passive
//   objects fall out of it, each at a drop cost of 1 + a uniform draw in [0, 2).
// - Otherwise the volume costs are 1 + an exponential draw (so never below 1, keeping the
//   planner's bound admissible), and the pose costs are uniform draws.
// - In 40 % of steps nothing moves; otherwise each passive object jumps by exactly ±10 cm along
//   one axis. Configurations reached by different orders are then identical or 10 cm apart,
//   never "similar but different", so reusing cached outcomes is exact.
#pragma once

#include <atomic>
#include <cstdint>

#include "common/search/simulator.h"

namespace sda {

class SyntheticSimulator final : public Simulator {
 public:
  explicit SyntheticSimulator(std::uint64_t seed, double failure_rate = 0.1, double delay_seconds = 0)
      : seed_(seed), failure_rate_(failure_rate), delay_(delay_seconds) {}

  Outcome simulate(const Job& job) const override;
  Outcome settle(const Configuration& configuration) const override;
  std::int64_t calls() const { return calls_; }

 private:
  std::uint64_t seed_;
  double failure_rate_;
  double delay_;
  mutable std::atomic<std::int64_t> calls_{0};
};

// n objects on a lattice, for the synthetic simulator.
Configuration synthetic_configuration(int objects);

}  // namespace sda
