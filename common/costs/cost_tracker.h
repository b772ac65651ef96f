// The four costs over passive objects, fed one sample of all their poses at a time, so that a
// running simulation can compare its cost so far with its budget.
#pragma once

#include <vector>

#include "common/costs/costs.h"
#include "common/costs/swept_volume.h"

namespace sda {

class CostTracker {
 public:
  // One generator per passive object, borrowed; they must outlive the tracker.
  CostTracker(std::vector<const SweepGenerator*> generators, const PoseWeights& weights);

  // With finite drops: what passive object i would cost if it fell out (drop_cost(), ≥ 1).
  // Without them every object's is infinite: it cannot fall out and still leave a step.
  void set_drop_costs(std::vector<double> drop_costs);
  // Passive object i fell out of the workspace: it leaves costs(), and its drop cost enters running().
  void drop(std::size_t i);

  // poses[i] is passive object i's pose at this sample.
  void add(const std::vector<Pose>& poses);
  // Over the passive objects that did not fall out.
  Costs costs() const;
  // A lower bound on the step's final cost less one per fallen object, which together with the
  // search's bound on the rest (one per object still in the pile before this step) bounds a
  // completion. Without drops, the running value of `kind`; for path length and both volumes it
  // never decreases, so a value above a budget is a proven lower bound. With drops, an object
  // that may still fall counts at most its drop cost less one (docs/costs.md#drops).
  double running(CostKind kind) const;
  // running() of every kind: what a budget-stopped step reports.
  Costs running_costs() const;

 private:
  std::vector<SweptVolumeAccumulator> volume_;
  std::vector<SweptVolumeAccumulator> weighted_volume_;
  std::vector<Pose> first_, last_;
  std::vector<double> path_;
  std::vector<double> drop_cost_;  // per passive object, infinite without drops
  std::vector<bool> dropped_;
  bool started_ = false;
};

}  // namespace sda
