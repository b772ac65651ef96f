// Why a search stopped, as OMPL's PlannerStatus or a MIP solver's status says it: in the plan,
// in its report and in the farm's final plan message.
#pragma once

#include <optional>
#include <string_view>

namespace sda {

enum class PlanStatus {
  optimal,      // the search ended: the best sequence is proven optimal
  gap_reached,  // (best − lower bound) / best ≤ the settings' gap
  time_limit,   // stopped at the time limit: the best found so far, with its proven gap
  interrupted,  // stopped on request (SIGINT, SIGTERM): likewise
};

std::string_view to_string(PlanStatus status);
std::optional<PlanStatus> parse_plan_status(std::string_view name);  // "optimal", "gap_reached", …

}  // namespace sda
