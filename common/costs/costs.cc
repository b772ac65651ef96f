#include "common/costs/costs.h"

#include <algorithm>

namespace sda {

double Costs::value(CostKind kind) const { return const_cast<Costs&>(*this).value(kind); }

double& Costs::value(CostKind kind) {
  switch (kind) {
    case CostKind::pose_shift:
      return pose_shift;
    case CostKind::path_length:
      return path_length;
    case CostKind::swept_volume:
      return swept_volume;
    case CostKind::weighted_swept_volume:
      return weighted_swept_volume;
  }
  return weighted_swept_volume;
}

double pose_shift(const std::vector<Pose>& poses) {
  if (poses.size() < 2) return 0;
  return (poses.back().position - poses.front().position).norm();
}

double path_length(const std::vector<Pose>& poses) {
  double length = 0;
  for (std::size_t i = 1; i < poses.size(); ++i) length += (poses[i].position - poses[i - 1].position).norm();
  return length;
}

Costs passive_costs(const std::vector<PassiveMotion>& passive, const PoseWeights& weights) {
  Costs c;
  for (const PassiveMotion& m : passive) {
    c.pose_shift = std::max(c.pose_shift, pose_shift(*m.poses));
    c.path_length = std::max(c.path_length, path_length(*m.poses));
    c.swept_volume = std::max(c.swept_volume, swept_volume(*m.generator, *m.poses));
    c.weighted_swept_volume = std::max(c.weighted_swept_volume, swept_volume(*m.generator, *m.poses, &weights));
  }
  return c;
}

}  // namespace sda
