// The four manipulation costs of the paper (§IV) by name, and the pose weights of c_w.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace sda {

enum class CostKind { pose_shift, path_length, swept_volume, weighted_swept_volume };

inline constexpr std::array<CostKind, 4> kAllCostKinds{CostKind::pose_shift, CostKind::path_length,
                                                       CostKind::swept_volume, CostKind::weighted_swept_volume};

std::string_view to_string(CostKind kind);
std::optional<CostKind> parse_cost_kind(std::string_view name);
// True for c_v and c_w: at least 1 for every step with passive objects (the admissible bound).
bool is_volume_cost(CostKind kind);
// True for the costs whose running value never decreases: those a simulation may stop on.
bool is_monotone_cost(CostKind kind);

// Weights of the 6-D pose (x, y, z, roll, pitch, yaw) for c_w.
using PoseWeights = std::array<double, 6>;
// The paper's: vertical motion counts double (objects dropping off a shelf or out of a container).
inline constexpr PoseWeights kPaperPoseWeights{1, 1, 2, 1, 1, 1};

}  // namespace sda
