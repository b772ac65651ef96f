#include "common/costs/cost_kind.h"

namespace sda {

std::string_view to_string(CostKind kind) {
  switch (kind) {
    case CostKind::pose_shift:
      return "pose_shift";
    case CostKind::path_length:
      return "path_length";
    case CostKind::swept_volume:
      return "swept_volume";
    case CostKind::weighted_swept_volume:
      return "weighted_swept_volume";
  }
  return "?";
}

std::optional<CostKind> parse_cost_kind(std::string_view name) {
  for (CostKind k : kAllCostKinds)
    if (to_string(k) == name) return k;
  return std::nullopt;
}

bool is_volume_cost(CostKind kind) { return kind == CostKind::swept_volume || kind == CostKind::weighted_swept_volume; }

bool is_monotone_cost(CostKind kind) { return kind != CostKind::pose_shift; }

}  // namespace sda
