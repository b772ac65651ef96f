#include "apps/cli/plan_run.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <sstream>

#include "apps/cli/exit_codes.h"
#include "apps/cli/plan_piles.h"
#include "apps/cli/simulator_farm.h"
#include "common/scene/scene_loader.h"
#include "common/search/perceived_configuration.h"
#include "common/search/thread_pool_dispatcher.h"
#include "common/util/text_file.h"
#include "coordinator/report/plan_page.h"
#include "worker/engines/both_engines.h"
#include "worker/simulation/independent_piles.h"

namespace sda::cli {

PlanRun::PlanRun(const std::string& scene_file, const boost::program_options::variables_map& vm,
                 const PlannerFlags& flags)
    : PlanRun(load_scene(scene_file), vm, flags) {}

PlanRun::PlanRun(Scene loaded, const boost::program_options::variables_map& vm, const PlannerFlags& flags)
    : file(loaded.source),
      scene(std::move(loaded)),
      settings(planner_settings(scene, vm, flags)),
      stack(scene, cli::engine_choice(flags, scene), settings.threshold, simulation_settings(scene, flags.set)),
      piles(flags.independent_piles),
      planner_flags(flags) {
  say_the_scenes_engine(flags.engine, scene);
  virtual_farm_settings(flags, 1);  // refuses bad values before any work
  if (piles && flags.virtual_workers > 0)
    throw UsageError("--piles and --virtual-workers do not go together yet: plan piles on real simulators");
}

std::string PlanRun::engine_name() const { return std::string(to_string(engine_choice())); }

ReportContext PlanRun::report_context(const std::string& command, int simulators, const Outcome& settled) const {
  ReportContext context;
  context.command = command;
  context.simulators = simulators;
  context.engine = engine_choice();
  context.simulation_settings = settings_table();
  context.settle = settled;
  if (const BothEnginesSimulator* both = stack.both()) {
    context.both_engine_simulations = both->simulations();
    context.engine_disagreements = both->disagreements();
    for (const auto& d : both->kept_disagreements()) context.disagreements.push_back({d.objects, d.active, d.verdicts});
  }
  return context;
}

std::vector<std::pair<std::string, double>> PlanRun::settings_table() const {
  auto table = sda::settings_table(stack.settings(), jobs_engine(stack.engine()));
  if (stack.both())  // Simbody's table has the shared settings; MuJoCo adds its own
    for (const auto& entry : sda::settings_table(stack.settings(), EngineKind::mujoco))
      if (entry.first.rfind("mujoco_", 0) == 0) table.push_back(entry);
  table.emplace_back("locality", settings.local ? 1 : 0);
  if (settings.local) {
    const LocalitySettings l;
    table.emplace_back("locality_margin_m", l.margin);
    table.emplace_back("locality_rest_distance_m", l.rest_distance);
    table.emplace_back("locality_rest_angle_rad", l.rest_angle);
    table.emplace_back("locality_max_widenings", l.max_widenings);
  }
  return table;
}

std::string PlanRun::engines_summary(const ReportContext& context) const {
  if (!stack.both()) return "";
  std::string out = "engines: simbody and mujoco disagreed on " + std::to_string(context.engine_disagreements) +
                    " of " + std::to_string(context.both_engine_simulations) +
                    " removals simulated (each node's cost is the worse of the two)\n";
  constexpr std::size_t kShown = 5;
  for (std::size_t i = 0; i < context.disagreements.size() && i < kShown; ++i) {
    const auto& d = context.disagreements[i];
    out += "  removing " + scene.objects[d.active].name + " from " + std::to_string(d.remaining.size()) +
           " objects: " + d.verdicts + "\n";
  }
  if (context.disagreements.size() > kShown)
    out += "  … and " + std::to_string(context.engine_disagreements - kShown) + " more in the report\n";
  return out;
}

std::string PlanRun::locality_summary() const {
  if (!settings.local) return "";
  const LocalSimulator::Counters c = stack.locality();
  char line[256];
  std::snprintf(line, sizeof line,
                "locality: %lld of %lld removals certified with fewer objects, %.1f objects simulated per removal "
                "of %.1f, %lld widenings, %lld whole, %lld simulations reused from the local cache\n",
                static_cast<long long>(c.local), static_cast<long long>(c.jobs),
                c.jobs ? static_cast<double>(c.objects) / c.jobs : 0.0,
                c.jobs ? static_cast<double>(c.configuration_objects) / c.jobs : 0.0,
                static_cast<long long>(c.widenings), static_cast<long long>(c.whole), static_cast<long long>(c.reused));
  return line;
}

namespace {

Plan plan_with(const PlanRun& run, const Simulator& simulator, PlannerSettings settings, const Configuration& root,
               int workers, const std::function<void(const PlanProgress&)>& progress) {
  const std::unique_ptr<JobDispatcher> dispatcher = simulator_farm(simulator, workers, run.planner_flags, settings);
  Planner planner(run.scene, *dispatcher, settings);
  if (progress) planner.on_progress(progress);
  Plan plan = planner.plan(root);
  plan.virtual_farm = virtual_farm_figures(*dispatcher);
  return plan;
}

}  // namespace

Plan plan_root(const PlanRun& run, const Configuration& root, int workers,
               const std::function<void(const PlanProgress&)>& progress, std::string& note) {
  const auto search_pile = [&](const Configuration& pile_root, const Configuration& others,
                               const PlannerSettings& settings, int, std::string& breach) {
    const PileSimulator pile(run.scene, run.stack, others);
    Plan plan = plan_with(run, pile, settings, pile_root, workers, progress);
    breach = pile.breach();
    return plan;
  };
  const auto search_whole = [&] { return plan_with(run, run.stack, run.settings, root, workers, progress); };
  return plan_by_piles(run, root, search_pile, search_whole, note);
}

void say_the_scenes_engine(const std::string& engine_flag, const Scene& scene) {
  if (engine_flag.empty() && !scene.settled_with.empty())
    std::fprintf(stderr, "engine: %s, the one %s was settled with (--engine to choose another)\n",
                 scene.settled_with.c_str(), scene.source.c_str());
}

SimulationSettings simulation_settings(const Scene& scene, const std::vector<std::string>& set) {
  try {
    SimulationSettings settings = settings_for(scene, set);
    if (!scene.settled_settings.empty()) {
      std::string named;
      for (const auto& [name, value] : scene.settled_settings) {
        std::ostringstream v;
        v << value;
        named += (named.empty() ? "" : ", ") + name + "=" + v.str();
      }
      std::fprintf(stderr, "simulation: %s, the settings %s was settled with%s\n", named.c_str(), scene.source.c_str(),
                   set.empty() ? "" : " (then --set)");
    }
    return settings;
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

Outcome settle_perceived(const Simulator& simulator, const Scene& scene, std::string_view engine) {
  Outcome settled = simulator.settle(perceived_configuration(scene));
  if (settled.status == OutcomeStatus::ok) return settled;
  if (scene.settled_with.empty() || scene.settled_with == engine)
    throw UsageError(scene.source + " does not come to rest: " + settled.message);
  const std::string other(engine);
  throw UsageError(scene.source + " was settled with " + scene.settled_with + " and does not come to rest in " + other +
                   ": " + settled.message + " (run it with --engine " + scene.settled_with + ", or settle it in " +
                   other + " first: sda scene settle " + scene.source + " -o OUT --engine " + other + ")");
}

Outcome PlanRun::settle_root() const { return settle_perceived(stack, scene, to_string(jobs_engine(engine_choice()))); }

void write_plan_files(const PlanRun& run, const Plan& plan, const ReportContext& context, const PlanOutputs& outputs,
                      std::ostream& out) {
  if (outputs.report.empty() && outputs.html.empty()) return;
  const std::string json = plan_report_json(run.scene, run.settings, plan, context);
  if (!outputs.report.empty()) {
    write_text_file(outputs.report, json + "\n");
    out << "report: " << outputs.report << "\n";
  }
  if (!outputs.html.empty()) {
    write_text_file(outputs.html, plan_page_html(json));
    out << "page: " << outputs.html << "\n";
  }
}

void write_plan_outputs(const PlanRun& run, const Plan& plan, const ReportContext& context, const PlanOutputs& outputs,
                        std::ostream& out) {
  print_plan_summary(run.scene, run.settings, plan, out);
  write_plan_files(run, plan, context, outputs, out);
}

int plan_exit_code(const Plan& plan) {
  if (plan.status == PlanStatus::time_limit || plan.status == PlanStatus::interrupted) return kExitUnproven;
  return plan.ranked.empty() ? kExitNo : kExitOk;
}

namespace {
std::atomic<bool> stop_requested{false};
// The first signal asks the search to stop and write what it has; a second one ends the process.
void on_stop_signal(int signal) {
  if (stop_requested.exchange(true)) {
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  }
}
}  // namespace

const std::atomic<bool>& stop_on_signals() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  return stop_requested;
}

std::string command_line(const std::string& program, const std::vector<std::string>& args) {
  std::string line = program;
  for (const auto& a : args) line += " " + a;
  return line;
}

}  // namespace sda::cli
