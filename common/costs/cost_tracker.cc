#include "common/costs/cost_tracker.h"

#include <algorithm>
#include <limits>

namespace sda {

CostTracker::CostTracker(std::vector<const SweepGenerator*> generators, const PoseWeights& weights)
    : path_(generators.size(), 0.0),
      drop_cost_(generators.size(), std::numeric_limits<double>::infinity()),
      dropped_(generators.size(), false) {
  for (const SweepGenerator* g : generators) {
    volume_.emplace_back(*g);
    weighted_volume_.emplace_back(*g, &weights);
  }
}

void CostTracker::add(const std::vector<Pose>& poses) {
  for (std::size_t i = 0; i < poses.size(); ++i) {
    volume_[i].add(poses[i]);
    weighted_volume_[i].add(poses[i]);
    if (started_) path_[i] += (poses[i].position - last_[i].position).norm();
  }
  if (!started_) first_ = poses;
  last_ = poses;
  started_ = true;
}

void CostTracker::set_drop_costs(std::vector<double> drop_costs) {
  drop_cost_ = std::move(drop_costs);
  drop_cost_.resize(volume_.size(), std::numeric_limits<double>::infinity());
}

void CostTracker::drop(std::size_t i) { dropped_.at(i) = true; }

Costs CostTracker::costs() const {
  Costs c;
  for (std::size_t i = 0; i < volume_.size(); ++i) {
    if (dropped_[i]) continue;
    c.pose_shift = std::max(c.pose_shift, started_ ? (last_[i].position - first_[i].position).norm() : 0.0);
    c.path_length = std::max(c.path_length, path_[i]);
    c.swept_volume = std::max(c.swept_volume, volume_[i].ratio());
    c.weighted_swept_volume = std::max(c.weighted_swept_volume, weighted_volume_[i].ratio());
  }
  return c;
}

double CostTracker::running(CostKind kind) const {
  double fallen = 0, value = 0;
  for (std::size_t i = 0; i < volume_.size(); ++i) {
    if (dropped_[i]) {
      fallen += drop_cost_[i] - 1;
      continue;
    }
    double v = 0;
    switch (kind) {
      case CostKind::swept_volume:
        v = volume_[i].ratio();
        break;
      case CostKind::weighted_swept_volume:
        v = weighted_volume_[i].ratio();
        break;
      case CostKind::path_length:
        v = path_[i];
        break;
      case CostKind::pose_shift:
        if (started_) v = (last_[i].position - first_[i].position).norm();
        break;
    }
    // Either it stays, and its cost only grows, or it falls, and adds its drop cost less one.
    value = std::max(value, std::min(v, drop_cost_[i] - 1));
  }
  return fallen + value;
}

Costs CostTracker::running_costs() const {
  return {running(CostKind::pose_shift), running(CostKind::path_length), running(CostKind::swept_volume),
          running(CostKind::weighted_swept_volume)};
}

}  // namespace sda
