// Where a command's jobs run: the embedded simulator threads, or with --virtual-workers a
// virtual farm over them (docs/scaling.md#the-virtual-farm).
#pragma once

#include <memory>

#include "apps/cli/planner_flags.h"
#include "common/search/job_dispatcher.h"
#include "common/search/simulator.h"
#include "coordinator/search/planner.h"

namespace sda::cli {

// `workers` real threads on `simulator` (borrowed). With a virtual farm, `settings.clock`
// becomes its clock, so that time limits and planning times are virtual seconds; the
// dispatcher must then outlive every use of `settings`. Throws UsageError for bad flags.
std::unique_ptr<JobDispatcher> simulator_farm(const Simulator& simulator, int workers, const PlannerFlags& flags,
                                              PlannerSettings& settings);

// What the virtual farm did, or nullopt for simulator threads.
std::optional<VirtualFarmFigures> virtual_farm_figures(const JobDispatcher& dispatcher);

}  // namespace sda::cli
