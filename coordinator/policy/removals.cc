#include "coordinator/policy/removals.h"

namespace sda {

std::map<int, Outcome> simulate_removals(JobDispatcher& dispatcher, const PlannerSettings& settings,
                                         const Configuration& configuration, const std::vector<int>& objects,
                                         bool record_trajectories) {
  std::map<std::int64_t, int> object_of_job;
  for (int object : objects) {
    Job job = removal_job(settings, configuration, object);
    job.id = static_cast<std::int64_t>(object_of_job.size()) + 1;
    job.record_trajectories = record_trajectories;
    object_of_job[job.id] = object;
    dispatcher.submit(job);
  }
  std::map<int, Outcome> out;
  for (std::size_t i = 0; i < object_of_job.size(); ++i) {
    Outcome o = dispatcher.wait_any();
    const auto it = object_of_job.find(o.job_id);
    if (it != object_of_job.end()) out[it->second] = std::move(o);
  }
  return out;
}

}  // namespace sda
