// What `sda plan` (and later the farm's coordinator) reports: a readable summary and a JSON
// report that holds everything needed to understand and repeat the plan.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "common/scene/scene.h"
#include "coordinator/search/planner.h"

namespace sda {

// A removal on which two engines disagreed (sda plan --engine both).
struct EngineDisagreementRecord {
  std::vector<int> remaining;  // the configuration's objects, the active one among them
  int active = -1;
  std::string verdicts;  // both engines'
};

struct ReportContext {
  std::string command;         // the command line that produced the plan
  std::string policy = "sda";  // sda plan --policy: "sda" is the search, the others a rollout
  int simulators = 1;
  std::optional<EngineChoice> engine;                               // none: the settings' engine
  std::vector<std::pair<std::string, double>> simulation_settings;  // name, value
  Outcome settle;                                                   // the root configuration's settling
  // With both engines: the removals simulated, how many the engines disagreed on, and those
  // kept (the first 1,000).
  std::int64_t both_engine_simulations = 0, engine_disagreements = 0;
  std::vector<EngineDisagreementRecord> disagreements;
  // On a farm: what it refused or dropped, by kind (the report's "refused" object); empty elsewhere.
  std::vector<std::pair<std::string, std::int64_t>> refused;
};

// "TITLE a → b → c: cost …", then a line per step.
void print_sequence(const Scene& scene, const PlannerSettings& settings, const RankedSequence& seq, const char* title,
                    std::ostream& out);
void print_plan_summary(const Scene& scene, const PlannerSettings& settings, const Plan& plan, std::ostream& out);
// The JSON report's format version (its "report" key). Raised when a key is renamed or removed
// or its meaning changes; docs/schemas/plan-report.schema.json describes this version.
inline constexpr int kPlanReportVersion = 1;

// The JSON report as text (scene, settings, versions, sequences with every step's four costs
// and status, statistics, timings).
std::string plan_report_json(const Scene& scene, const PlannerSettings& settings, const Plan& plan,
                             const ReportContext& context);

}  // namespace sda
