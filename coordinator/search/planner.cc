#include "coordinator/search/planner.h"

#include <limits>
#include <stdexcept>

#include "common/search/events.h"
#include "common/util/enum_names.h"
#include "coordinator/search/branch_and_bound.h"

namespace sda {

namespace {

constexpr EnumNames<SearchMode, 2> kModeNames{{{SearchMode::paper, "paper"}, {SearchMode::best, "best"}}};

}  // namespace

std::string_view to_string(SearchMode mode) { return name_of(kModeNames, mode); }

std::optional<SearchMode> parse_search_mode(std::string_view name) { return parse_name(kModeNames, name); }

double Plan::gap() const {
  if (ranked.empty()) return std::numeric_limits<double>::infinity();
  const double best = ranked.front().cost;
  if (lower_bound >= best) return 0;
  return best > 0 ? (best - lower_bound) / best : std::numeric_limits<double>::infinity();
}

double event_price(const PlannerSettings& settings, const Configuration& before, const Outcome& outcome) {
  if (settings.event_cost == 0 || outcome.status != OutcomeStatus::ok) return 0;
  return settings.event_cost * count_events(before, outcome);
}

double ranking_cost(const PlannerSettings& settings, const Configuration& before, const Outcome& outcome) {
  return outcome.cost(settings.cost) + event_price(settings, before, outcome);
}

Job removal_job(const PlannerSettings& settings, const Configuration& configuration, int active) {
  Job job;
  job.configuration = configuration;
  job.active = active;
  job.cost = settings.cost;
  job.weights = settings.weights;
  job.engine = settings.engine;
  job.local = settings.local;
  job.drops = settings.drops;
  return job;
}

Planner::Planner(const Scene& scene, JobDispatcher& dispatcher, PlannerSettings settings)
    : scene_(&scene), dispatcher_(&dispatcher), settings_(std::move(settings)) {
  if (settings_.top_k < 1) throw std::invalid_argument("top-k must be at least 1");
}

Plan Planner::plan(const Configuration& root) {
  return branch_and_bound(*scene_, *dispatcher_, settings_, hooks_, preloaded_, root);
}

}  // namespace sda
