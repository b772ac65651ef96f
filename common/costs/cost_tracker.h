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

  // poses[i] is passive object i's pose at this sample.
  void add(const std::vector<Pose>& poses);
  Costs costs() const;
  // The running value of `kind`; for path length and both volumes it never decreases, so a
  // value above a budget is a proven lower bound.
  double running(CostKind kind) const;

 private:
  std::vector<SweptVolumeAccumulator> volume_;
  std::vector<SweptVolumeAccumulator> weighted_volume_;
  std::vector<Pose> first_, last_;
  std::vector<double> path_;
  bool started_ = false;
};

}  // namespace sda
