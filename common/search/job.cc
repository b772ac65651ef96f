#include "common/search/job.h"

#include <algorithm>

#include "common/util/enum_names.h"

namespace sda {
namespace {

constexpr EnumNames<OutcomeStatus, 8> kStatusNames{{{OutcomeStatus::ok, "ok"},
                                                    {OutcomeStatus::exceeds_budget, "exceeds_budget"},
                                                    {OutcomeStatus::active_moved, "active_moved"},
                                                    {OutcomeStatus::out_of_workspace, "out_of_workspace"},
                                                    {OutcomeStatus::planning_failure, "planning_failure"},
                                                    {OutcomeStatus::unstable_start, "unstable_start"},
                                                    {OutcomeStatus::simulation_failed, "simulation_failed"},
                                                    {OutcomeStatus::gripper_blocked, "gripper_blocked"}}};
constexpr EnumNames<DropPolicy, 2> kDropNames{{{DropPolicy::finite, "finite"}, {DropPolicy::infinite, "infinite"}}};

}  // namespace

std::string_view to_string(OutcomeStatus status) { return name_of(kStatusNames, status); }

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

void append_exact(std::vector<double>& key, const Configuration& configuration) {
  for (std::size_t i = 0; i < configuration.objects.size(); ++i) {
    const Pose& p = configuration.poses[i];
    key.push_back(configuration.objects[i]);
    key.insert(key.end(), p.position.data(), p.position.data() + 3);
    key.insert(key.end(), p.orientation.coeffs().data(), p.orientation.coeffs().data() + 4);
  }
}

void add_resting_objects(Outcome& outcome, const Configuration& resting) {
  outcome.child = merged(outcome.child, resting);
  if (outcome.trajectories.empty()) return;
  const std::size_t samples = outcome.trajectories.front().poses.size();
  for (std::size_t i = 0; i < resting.objects.size(); ++i)
    outcome.trajectories.push_back({resting.objects[i], std::vector<Pose>(samples, resting.poses[i])});
  std::sort(outcome.trajectories.begin(), outcome.trajectories.end(),
            [](const ObjectTrajectory& a, const ObjectTrajectory& b) { return a.object < b.object; });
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
  return has_infinite_cost(status) ? std::numeric_limits<double>::infinity() : costs.value(kind) + drop_cost();
}

double Outcome::drop_cost() const {
  double sum = 0;
  for (const Drop& d : dropped) sum += d.cost;
  return sum;
}

std::string_view to_string(DropPolicy policy) { return name_of(kDropNames, policy); }

std::optional<DropPolicy> parse_drop_policy(std::string_view name) { return parse_name(kDropNames, name); }

Outcome failed_outcome(const Job& job, const std::string& why) {
  Outcome out;
  out.job_id = job.id;
  out.status = OutcomeStatus::simulation_failed;
  out.message = why;
  out.child = without(job.configuration, job.active);
  return out;
}

}  // namespace sda
