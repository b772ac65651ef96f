// Simulating chosen removals from one configuration at once, for the policies and their rollouts.
#pragma once

#include <map>
#include <vector>

#include "common/search/job.h"
#include "common/search/job_dispatcher.h"
#include "coordinator/search/planner.h"

namespace sda {

// Every object of `objects` removed from `configuration`, in parallel, to the end (no budget),
// with the settings' cost, weights, engine and locality. Blocks until all are back.
std::map<int, Outcome> simulate_removals(JobDispatcher& dispatcher, const PlannerSettings& settings,
                                         const Configuration& configuration, const std::vector<int>& objects,
                                         bool record_trajectories = false);

}  // namespace sda
