// The one path from a scene file to a plan, shared by `sda plan`, `sda-coordinator` and
// `sda experiment`: load → planner settings → simulator → settle → (plan, by the caller's
// dispatcher) → print → report.
#pragma once

#include <atomic>
#include <boost/program_options.hpp>
#include <functional>
#include <ostream>
#include <string>

#include "apps/cli/planner_flags.h"
#include "common/scene/scene.h"
#include "coordinator/report/plan_report.h"
#include "coordinator/search/planner.h"
#include "worker/engines/simulator_stack.h"

namespace sda::cli {

// A loaded scene with the settings the flags ask for and its simulator. Not movable: the
// simulator borrows the scene.
class PlanRun {
 public:
  // Throws SceneError for a bad scene file and UsageError for a bad flag.
  PlanRun(const std::string& scene_file, const boost::program_options::variables_map& vm, const PlannerFlags& flags);
  // A scene already loaded (sda serve's, from a bundle); `file` is its source.
  PlanRun(Scene loaded, const boost::program_options::variables_map& vm, const PlannerFlags& flags);
  PlanRun(const PlanRun&) = delete;
  PlanRun& operator=(const PlanRun&) = delete;

  // The perceived configuration, settled. Throws UsageError when it does not come to rest.
  Outcome settle_root() const;

  const std::string file;
  const Scene scene;
  PlannerSettings settings;
  // --engine's, with locality for the jobs that ask (--local) and sampling (--samples): what
  // every in-process job is simulated with. Settles the root.
  const SimulatorStack stack;
  const bool piles;                  // --piles
  const PlannerFlags planner_flags;  // as given, for what is built per plan (the virtual farm)

  EngineChoice engine_choice() const { return stack.engine(); }  // --engine
  std::string engine_name() const;                               // "simbody", "mujoco" or "both"
  // The report's context for `simulators` threads: command, engine, settings, settling, and
  // with both engines what they disagreed on.
  ReportContext report_context(const std::string& command, int simulators, const Outcome& settled) const;
  // The simulation settings for the report, locality's included.
  std::vector<std::pair<std::string, double>> settings_table() const;
  // "engines: …" for the summary with both engines: how often they disagreed, and on what.
  std::string engines_summary(const ReportContext& context) const;
  // "locality: …" for the summary, or "" without it.
  std::string locality_summary() const;
};

// Plans `root` with `workers` simulator threads. With --piles and more than one independent
// pile, each pile is planned alone (its own Planner, the time limit shared) and the plans are
// merged; should a simulation break the piles' independence, the whole configuration is planned
// instead and `note` says why. `progress` may be empty.
Plan plan_root(const PlanRun& run, const Configuration& root, int workers,
               const std::function<void(const PlanProgress&)>& progress, std::string& note);

// Without --engine (`engine_flag` empty), says on stderr that the scene's own engine is used.
void say_the_scenes_engine(const std::string& engine_flag, const Scene& scene);

// The simulation settings for `scene`: its settled_settings, then each --set. Says on stderr
// which of the scene's it uses. Throws UsageError naming the scene or the flag.
SimulationSettings simulation_settings(const Scene& scene, const std::vector<std::string>& set);

// The scene's perceived configuration, settled by `simulator` of `engine`. Throws UsageError,
// naming the scene file, when it does not come to rest, and both engines when the scene was
// settled with the other.
Outcome settle_perceived(const Simulator& simulator, const Scene& scene, std::string_view engine);

// Where a plan's results go.
struct PlanOutputs {
  std::string report;  // JSON report file, or empty
  std::string html;    // plan page file, or empty
};

// Writes the report and the page that `outputs` asks for, and says where to `out`.
void write_plan_files(const PlanRun& run, const Plan& plan, const ReportContext& context, const PlanOutputs& outputs,
                      std::ostream& out);
// Prints the summary to `out`, and writes the report and the page that `outputs` asks for.
void write_plan_outputs(const PlanRun& run, const Plan& plan, const ReportContext& context, const PlanOutputs& outputs,
                        std::ostream& out);

// kExitUnproven when the search stopped at its time limit or on a signal; else kExitOk when the
// plan has a sequence, kExitNo when none avoids an infinite-cost step.
int plan_exit_code(const Plan& plan);

// Makes SIGINT and SIGTERM set the flag returned (for PlannerSettings::interrupt) instead of
// ending the process, so that a stopped search still writes its report.
const std::atomic<bool>& stop_on_signals();

// `program` followed by `args`, as the report records the command.
std::string command_line(const std::string& program, const std::vector<std::string>& args);

}  // namespace sda::cli
