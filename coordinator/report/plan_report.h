// What `sda plan` (and later the farm's coordinator) reports: a readable summary and a JSON
// report that holds everything needed to understand and repeat the plan.
#pragma once

#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "common/scene/scene.h"
#include "coordinator/search/planner.h"

namespace sda {

struct ReportContext {
  std::string command;  // the command line that produced the plan
  int simulators = 1;
  std::vector<std::pair<std::string, double>> simulation_settings;  // name, value
  Outcome settle;                                                   // the root configuration's settling
};

void print_plan_summary(const Scene& scene, const PlannerSettings& settings, const Plan& plan, std::ostream& out);
// The JSON report as text (scene, settings, versions, sequences with every step's four costs
// and status, statistics, timings).
std::string plan_report_json(const Scene& scene, const PlannerSettings& settings, const Plan& plan,
                             const ReportContext& context);

}  // namespace sda
