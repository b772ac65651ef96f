#include "common/costs/cost_tracker.h"

#include <algorithm>

namespace sda {

CostTracker::CostTracker(std::vector<const SweepGenerator*> generators, const PoseWeights& weights)
    : path_(generators.size(), 0.0) {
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

Costs CostTracker::costs() const {
  Costs c;
  for (std::size_t i = 0; i < volume_.size(); ++i) {
    c.pose_shift = std::max(c.pose_shift, started_ ? (last_[i].position - first_[i].position).norm() : 0.0);
    c.path_length = std::max(c.path_length, path_[i]);
    c.swept_volume = std::max(c.swept_volume, volume_[i].ratio());
    c.weighted_swept_volume = std::max(c.weighted_swept_volume, weighted_volume_[i].ratio());
  }
  return c;
}

double CostTracker::running(CostKind kind) const {
  double value = 0;
  for (std::size_t i = 0; i < volume_.size(); ++i) {
    switch (kind) {
      case CostKind::swept_volume:
        value = std::max(value, volume_[i].ratio());
        break;
      case CostKind::weighted_swept_volume:
        value = std::max(value, weighted_volume_[i].ratio());
        break;
      case CostKind::path_length:
        value = std::max(value, path_[i]);
        break;
      case CostKind::pose_shift:
        if (started_) value = std::max(value, (last_[i].position - first_[i].position).norm());
        break;
    }
  }
  return value;
}

}  // namespace sda
