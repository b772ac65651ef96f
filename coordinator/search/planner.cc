#include "coordinator/search/planner.h"

#include <limits>
#include <stdexcept>

#include "coordinator/search/branch_and_bound.h"

namespace sda {

std::string_view to_string(SearchMode mode) { return mode == SearchMode::paper ? "paper" : "best"; }

std::string_view to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::optimal:
      return "optimal";
    case PlanStatus::gap_reached:
      return "gap_reached";
    case PlanStatus::time_limit:
      return "time_limit";
    case PlanStatus::interrupted:
      return "interrupted";
  }
  return "?";
}

double Plan::gap() const {
  if (ranked.empty()) return std::numeric_limits<double>::infinity();
  const double best = ranked.front().cost;
  if (lower_bound >= best) return 0;
  return best > 0 ? (best - lower_bound) / best : std::numeric_limits<double>::infinity();
}

Planner::Planner(const Scene& scene, JobDispatcher& dispatcher, PlannerSettings settings)
    : scene_(&scene), dispatcher_(&dispatcher), settings_(std::move(settings)) {
  if (settings_.top_k < 1) throw std::invalid_argument("top-k must be at least 1");
}

Plan Planner::plan(const Configuration& root) {
  return branch_and_bound(*scene_, *dispatcher_, settings_, hooks_, preloaded_, root);
}

}  // namespace sda
