// sda execute SCENE --policy P: the policy run closed-loop in a world simulation, from noisy
// perceptions; what the world did to the objects is the report.
#include <cstdio>
#include <iostream>
#include <memory>

#include "apps/cli/command.h"
#include "apps/cli/plan_run.h"
#include "apps/cli/planner_flags.h"
#include "apps/cli/policy_flag.h"
#include "apps/cli/simulator_farm.h"
#include "apps/cli/workers_flag.h"
#include "apps/sda/commands.h"
#include "common/search/pose_sampling.h"
#include "common/search/thread_pool_dispatcher.h"
#include "common/util/text_file.h"
#include "coordinator/report/execution_report.h"

namespace po = boost::program_options;

namespace sda::cli {

ExecutionSettings execution_settings(const PlanRun& run, const std::string& noise, const std::string& replan,
                                     std::uint64_t seed) {
  ExecutionSettings e;
  try {
    e.perception_noise = parse_pose_noise(noise);
  } catch (const std::invalid_argument& error) {
    throw UsageError(std::string("--perception-noise: ") + error.what());
  }
  if (replan != "always" && replan != "never")
    throw UsageError("--replan must be always or never, not '" + replan + "'");
  e.replan = replan == "always";
  e.seed = seed;
  e.planner = run.settings;
  return e;
}

namespace {

struct ExecuteFlags {
  int workers = 1;
  std::string policy = "sda", noise = "0.003,1", replan = "always", report;
  bool no_reuse = false;
  PlannerFlags planner;
};

void write_execution_report(const PlanRun& run, const Execution& done, const ExecuteFlags& f, const CommandLine& line) {
  std::vector<std::pair<std::string, std::string>> recorded = {
      {"command", command_line(line.name, line.args)},
      {"policy", f.policy},
      {"perception_noise", f.noise},
      {"replan", f.replan},
      {"seed", std::to_string(f.planner.seed)},
      {"engine", run.engine_name()},
      {"reuse", f.no_reuse ? "no" : "yes"},
      {"time_limit_s", std::to_string(f.planner.time_limit)},
      {"virtual_workers", std::to_string(f.planner.virtual_workers)},
      {"event_cost", std::to_string(f.planner.event_cost)}};
  for (const auto& [name, value] : run.settings_table())
    recorded.emplace_back("simulation." + name, std::to_string(value));
  write_text_file(f.report, execution_json(run.scene, done, recorded) + "\n");
  std::cout << "report: " << f.report << "\n";
}

int run_execute(const ExecuteFlags& f, const CommandLine& line) {
  check_workers(f.workers);
  PlanRun run(line.vm["scene"].as<std::string>(), line.vm, f.planner);
  if (f.planner.independent_piles) throw UsageError("--piles runs in sda plan and sda-coordinator only");
  const PolicyChoice choice = policy_from_flag(f.policy);
  const ExecutionSettings settings = execution_settings(run, f.noise, f.replan, f.planner.seed);
  const Outcome settled = run.settle_root();
  PlannerSettings planner_settings = with_policy_depth(run.settings, choice);
  const std::unique_ptr<JobDispatcher> dispatcher = simulator_farm(run.stack, f.workers, f.planner, planner_settings);
  PolicyContext context{&run.scene, dispatcher.get(), planner_settings, f.planner.seed, !f.no_reuse};
  const auto chosen = make_policy(choice.kind, context);
  std::cerr << "executing " << run.scene.name << ": " << run.scene.objects.size() << " objects, policy " << f.policy
            << ", perception noise " << f.noise << ", replan " << f.replan << ", " << run.engine_name() << "\n";
  int step = 0;
  const Execution done =
      execute(run.scene, settled.child, run.stack.reference(), *chosen, settings, [&](const ExecutedStep& s) {
        std::fprintf(stderr, "  step %d: %s\n", ++step,
                     s.removed >= 0 ? run.scene.objects[s.removed].name.c_str() : "-");
      });
  print_execution(run.scene, done, std::cout);
  if (!f.report.empty()) write_execution_report(run, done, f, line);
  return done.emptied ? kExitOk : kExitNo;
}

}  // namespace

int execute_command(const std::vector<std::string>& args) {
  auto f = std::make_shared<ExecuteFlags>();
  Command command{"sda execute", "sda execute SCENE --policy P",
                  "run a policy closed-loop: perceive with noise, decide, remove in a world simulation", "scene"};
  command.notes =
      "\n--seed seeds the perception noise, the random policy and robust samples alike.\n"
      "exit codes: 0 the scene was emptied, 1 the robot got stuck, 2 error\n";
  command.options = [f](po::options_description& o) {
    o.add_options()("policy", po::value(&f->policy)->default_value(f->policy), kPolicyHelp)(
        "perception-noise", po::value(&f->noise)->default_value(f->noise),
        "POS,ROT: standard deviations added to the true poses at every perception, metres per axis and degrees")(
        "replan", po::value(&f->replan)->default_value(f->replan),
        "always: decide again from every new perception; never: follow the first decision's whole order")(
        "no-reuse", po::bool_switch(&f->no_reuse),
        "sda: do not preload earlier decisions' outcomes into each new search");
    add_workers_flag(o, f->workers, "simulator threads for the policy (default: the cores)");
    o.add_options()("report", po::value(&f->report), "write the run as JSON to this file");
    add_planner_flags(o, f->planner);
  };
  command.run = [f](const CommandLine& line) { return run_execute(*f, line); };
  return run_command(command, args);
}

}  // namespace sda::cli
