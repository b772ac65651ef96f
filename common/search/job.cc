#include "common/search/job.h"

namespace sda {

std::string_view to_string(OutcomeStatus status) {
  switch (status) {
    case OutcomeStatus::ok:
      return "ok";
    case OutcomeStatus::exceeds_budget:
      return "exceeds_budget";
    case OutcomeStatus::active_moved:
      return "active_moved";
    case OutcomeStatus::out_of_workspace:
      return "out_of_workspace";
    case OutcomeStatus::planning_failure:
      return "planning_failure";
    case OutcomeStatus::unstable_start:
      return "unstable_start";
    case OutcomeStatus::simulation_failed:
      return "simulation_failed";
    case OutcomeStatus::gripper_blocked:
      return "gripper_blocked";
  }
  return "?";
}

Configuration merged(const Configuration& a, const Configuration& b) {
  Configuration m;
  std::size_t i = 0, j = 0;
  while (i < a.objects.size() || j < b.objects.size()) {
    const bool from_a = j == b.objects.size() || (i < a.objects.size() && a.objects[i] < b.objects[j]);
    m.objects.push_back(from_a ? a.objects[i] : b.objects[j]);
    m.poses.push_back(from_a ? a.poses[i++] : b.poses[j++]);
  }
  return m;
}

Configuration without(const Configuration& configuration, int object) {
  Configuration out;
  for (std::size_t i = 0; i < configuration.objects.size(); ++i)
    if (configuration.objects[i] != object) {
      out.objects.push_back(configuration.objects[i]);
      out.poses.push_back(configuration.poses[i]);
    }
  return out;
}

bool has_infinite_cost(OutcomeStatus status) {
  return status != OutcomeStatus::ok && status != OutcomeStatus::exceeds_budget;
}

double Outcome::cost(CostKind kind) const {
  return has_infinite_cost(status) ? std::numeric_limits<double>::infinity() : costs.value(kind);
}

}  // namespace sda
