// The paper's manipulation costs (§IV, eq. 1–4): each the maximum over the passive objects.
#pragma once

#include <vector>

#include "common/costs/cost_kind.h"
#include "common/costs/swept_volume.h"
#include "common/geometry/pose.h"

namespace sda {

struct Costs {
  double pose_shift = 0;             // c_p [m]
  double path_length = 0;            // c_l [m]
  double swept_volume = 0;           // c_v, ≥ 1 with passive objects; 0 with none
  double weighted_swept_volume = 0;  // c_w, likewise

  double value(CostKind kind) const;
  double& value(CostKind kind);
};

// ‖p_n − p_0‖ of the positions [m]; 0 for fewer than two poses.
double pose_shift(const std::vector<Pose>& poses);
// Σ ‖p_i − p_{i−1}‖ [m].
double path_length(const std::vector<Pose>& poses);

// One passive object's recorded motion. Both pointers are borrowed.
struct PassiveMotion {
  const SweepGenerator* generator;
  const std::vector<Pose>* poses;
};

// All four costs. With no passive objects (the last removal) every cost is 0.
Costs passive_costs(const std::vector<PassiveMotion>& passive, const PoseWeights& weights);

}  // namespace sda
