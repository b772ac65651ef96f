#include "common/search/plan_status.h"

#include "common/util/enum_names.h"

namespace sda {
namespace {

constexpr EnumNames<PlanStatus, 4> kStatusNames{{{PlanStatus::optimal, "optimal"},
                                                 {PlanStatus::gap_reached, "gap_reached"},
                                                 {PlanStatus::time_limit, "time_limit"},
                                                 {PlanStatus::interrupted, "interrupted"}}};

}  // namespace

std::string_view to_string(PlanStatus status) { return name_of(kStatusNames, status); }

std::optional<PlanStatus> parse_plan_status(std::string_view name) { return parse_name(kStatusNames, name); }

}  // namespace sda
