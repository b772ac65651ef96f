#include "common/costs/cost_kind.h"

#include "common/util/enum_names.h"

namespace sda {
namespace {

constexpr EnumNames<CostKind, 4> kNames{{{CostKind::pose_shift, "pose_shift"},
                                         {CostKind::path_length, "path_length"},
                                         {CostKind::swept_volume, "swept_volume"},
                                         {CostKind::weighted_swept_volume, "weighted_swept_volume"}}};

}  // namespace

std::string_view to_string(CostKind kind) { return name_of(kNames, kind); }

std::optional<CostKind> parse_cost_kind(std::string_view name) { return parse_name(kNames, name); }

bool is_volume_cost(CostKind kind) { return kind == CostKind::swept_volume || kind == CostKind::weighted_swept_volume; }

bool is_monotone_cost(CostKind kind) { return kind != CostKind::pose_shift; }

}  // namespace sda
