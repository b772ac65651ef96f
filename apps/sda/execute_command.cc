// sda execute SCENE --policy P: the policy run closed-loop in a world simulation, from noisy
// perceptions; what the world did to the objects is the report.
#include <boost/program_options.hpp>

#include <cstdio>
#include <iostream>
#include <thread>

#include "apps/cli/plan_run.h"
#include "apps/cli/planner_flags.h"
#include "apps/cli/policy_flag.h"
#include "apps/cli/run_guarded.h"
#include "apps/cli/scene_arguments.h"
#include "apps/cli/simulator_farm.h"
#include "apps/sda/commands.h"
#include "common/search/pose_sampling.h"
#include "common/search/sampling_simulator.h"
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

int execute_command(const std::vector<std::string>& args) {
  const int cores = std::max(1u, std::thread::hardware_concurrency());
  int workers = cores;
  std::string policy = "sda", noise = "0.003,1", replan = "always", report;
  PlannerFlags flags;
  po::options_description options(
      "sda execute SCENE — run a policy closed-loop: perceive with noise, decide, remove in a world simulation");
  options.add_options()("help,h", "print this help")("policy", po::value(&policy)->default_value(policy), kPolicyHelp)(
      "perception-noise", po::value(&noise)->default_value(noise),
      "POS,ROT: standard deviations added to the true poses at every perception, metres per axis and degrees")(
      "replan", po::value(&replan)->default_value(replan),
      "always: decide again from every new perception; never: follow the first decision's whole order")(
      "no-reuse", "sda: do not preload earlier decisions' outcomes into each new search")(
      "workers", po::value(&workers)->default_value(cores), "simulator threads for the policy (default: the cores)")(
      "report", po::value(&report), "write the run as JSON to this file");
  add_planner_flags(options, flags);
  po::variables_map vm;
  try {
    vm = parse_scene_arguments(args, options);
  } catch (const po::error& e) {
    std::cerr << "sda execute: " << e.what() << "\n" << options;
    return kExitError;
  }
  if (vm.count("help")) {
    std::cout << options
              << "\n--seed seeds the perception noise, the random policy and robust samples alike.\n"
                 "exit codes: 0 the scene was emptied, 1 the robot got stuck, 2 error\n";
    return kExitOk;
  }
  if (!vm.count("scene")) {
    std::cerr << "sda execute: expected `sda execute SCENE --policy P`\n" << options;
    return kExitError;
  }
  if (workers < 1) {
    std::cerr << "sda execute: --workers must be at least 1\n";
    return kExitError;
  }
  return run_guarded("sda execute", [&] {
    PlanRun run(vm["scene"].as<std::string>(), vm, flags);
    if (flags.independent_piles) throw UsageError("--piles runs in sda plan only");
    const PolicyChoice choice = policy_from_flag(policy);
    const ExecutionSettings settings = execution_settings(run, noise, replan, flags.seed);
    const Outcome settled = run.settle_root();
    const SamplingSimulator sampling(run.engine());
    PlannerSettings planner_settings = with_policy_depth(run.settings, choice);
    const std::unique_ptr<JobDispatcher> dispatcher = simulator_farm(sampling, workers, flags, planner_settings);
    PolicyContext context{&run.scene, dispatcher.get(), planner_settings, flags.seed, !vm.count("no-reuse")};
    const auto chosen = make_policy(choice.kind, context);
    std::cerr << "executing " << run.scene.name << ": " << run.scene.objects.size() << " objects, policy " << policy
              << ", perception noise " << noise << ", replan " << replan << ", " << run.engine_name() << "\n";
    int step = 0;
    const Execution done =
        execute(run.scene, settled.child, *run.simulator, *chosen, settings, [&](const ExecutedStep& s) {
          std::fprintf(stderr, "  step %d: %s\n", ++step,
                       s.removed >= 0 ? run.scene.objects[s.removed].name.c_str() : "-");
        });
    print_execution(run.scene, done, std::cout);
    if (!report.empty()) {
      std::vector<std::pair<std::string, std::string>> recorded = {
          {"command", command_line("sda execute", args)},
          {"policy", policy},
          {"perception_noise", noise},
          {"replan", replan},
          {"seed", std::to_string(flags.seed)},
          {"engine", run.engine_name()},
          {"reuse", vm.count("no-reuse") ? "no" : "yes"},
          {"time_limit_s", std::to_string(flags.time_limit)},
          {"virtual_workers", std::to_string(flags.virtual_workers)}};
      for (const auto& [name, value] : run.settings_table())
        recorded.emplace_back("simulation." + name, std::to_string(value));
      write_text_file(report, execution_json(run.scene, done, recorded) + "\n");
      std::cout << "report: " << report << "\n";
    }
    return done.emptied ? kExitOk : kExitNo;
  });
}

}  // namespace sda::cli
