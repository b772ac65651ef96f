// sda execute SCENE --policy P: the policy run closed-loop in a world simulation, from noisy
// perceptions; what the world did to the objects is the report.
#include <cstdio>
#include <iostream>
#include <memory>

#include "apps/cli/command.h"
#include "apps/cli/farm_key_flag.h"
#include "apps/cli/lcm_url.h"
#include "apps/cli/plan_run.h"
#include "apps/cli/planner_flags.h"
#include "apps/cli/policy_flag.h"
#include "apps/cli/service_client.h"
#include "apps/cli/simulator_farm.h"
#include "apps/cli/workers_flag.h"
#include "apps/sda/commands.h"
#include "common/farm/scene_bundle.h"
#include "common/search/pose_sampling.h"
#include "common/search/thread_pool_dispatcher.h"
#include "common/util/text_file.h"
#include "coordinator/report/execution_report.h"

namespace po = boost::program_options;

namespace sda::cli {

void check_perception_draws(int draws) {
  if (draws < 1 || draws > 1000)
    throw UsageError("--perception-draws must be in 1..1000, not " + std::to_string(draws));
}

ExecutionSettings execution_settings(const PlanRun& run, const std::string& noise, const std::string& replan,
                                     std::uint64_t seed, int perception_draws) {
  ExecutionSettings e;
  check_perception_draws(perception_draws);
  e.perception_draws = perception_draws;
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
  int perception_draws = ExecutionSettings{}.perception_draws;
  bool no_reuse = false;
  PlannerFlags planner;
  // --service: the policy is a running sda serve's, asked over the bus.
  bool service = false;
  std::string url, farm_id = "sda";
  std::optional<std::string> key_file;
  double service_timeout = 60;
};

// The policy: the embedded one, or with --service the service's (`client` then made here).
std::unique_ptr<Policy> chosen_policy(const ExecuteFlags& f, const PlanRun& run, const PolicyChoice& choice,
                                      const PolicyContext& context, const CommandLine& line,
                                      std::unique_ptr<ServiceClient>& client) {
  if (!f.service) return make_policy(choice.kind, context);
  if (!(f.service_timeout > 0)) throw UsageError("--service-timeout must be > 0 seconds");
  client = std::make_unique<ServiceClient>(lcm_url(f.url), farm_key_from(f.key_file), f.farm_id);
  ServiceAsk ask;
  ask.policy = f.policy;
  ask.time_limit = f.planner.time_limit;
  ask.gap = line.vm["gap"].defaulted() ? -1 : f.planner.gap;
  ask.engine = run.engine_name();
  ask.timeout = f.service_timeout;
  return service_policy(*client, run.scene, bundle_scene(run.file, run.scene), ask, choice.kind);
}

void write_execution_report(const PlanRun& run, const Execution& done, const ExecuteFlags& f, const CommandLine& line) {
  std::vector<std::pair<std::string, std::string>> recorded = {
      {"command", command_line(line.name, line.args)},
      {"policy", f.policy},
      {"perception_noise", f.noise},
      {"perception_draws", std::to_string(f.perception_draws)},
      {"replan", f.replan},
      {"seed", std::to_string(f.planner.seed)},
      {"engine", run.engine_name()},
      {"reuse", f.no_reuse ? "no" : "yes"},
      {"time_limit_s", std::to_string(f.planner.time_limit)},
      {"virtual_workers", std::to_string(f.planner.virtual_workers)},
      {"event_cost", std::to_string(f.planner.event_cost)},
      {"service", f.service ? "yes" : "no"}};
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
  const ExecutionSettings settings = execution_settings(run, f.noise, f.replan, f.planner.seed, f.perception_draws);
  const Outcome settled = run.settle_root();
  PlannerSettings planner_settings = with_policy_depth(run.settings, choice);
  const std::unique_ptr<JobDispatcher> dispatcher = simulator_farm(run.stack, f.workers, f.planner, planner_settings);
  PolicyContext context{&run.scene, dispatcher.get(), planner_settings, f.planner.seed, !f.no_reuse};
  std::unique_ptr<ServiceClient> client;
  const auto chosen = chosen_policy(f, run, choice, context, line, client);
  std::cerr << "executing " << run.scene.name << ": " << run.scene.objects.size() << " objects, policy " << f.policy
            << (f.service ? " of the service on " + lcm_url(f.url) : std::string()) << ", perception noise " << f.noise
            << ", replan " << f.replan << ", " << run.engine_name() << "\n";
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
        "perception-draws", po::value(&f->perception_draws)->default_value(f->perception_draws), kPerceptionDrawsHelp)(
        "replan", po::value(&f->replan)->default_value(f->replan),
        "always: decide again from every new perception; never: follow the first decision's whole order")(
        "no-reuse", po::bool_switch(&f->no_reuse),
        "sda: do not preload earlier decisions' outcomes into each new search");
    add_workers_flag(o, f->workers, "simulator threads for the policy (default: the cores)");
    o.add_options()("report", po::value(&f->report), "write the run as JSON to this file")(
        "service", po::bool_switch(&f->service),
        "decide by asking a running sda serve (--policy, --time-limit, --gap and the engine go with each "
        "perception; its own planner flags hold the rest)")(
        "lcm-url", po::value(&f->url), "with --service: the bus (default: $LCM_DEFAULT_URL, else udpm multicast)")(
        "farm-id", po::value(&f->farm_id)->default_value(f->farm_id), "with --service: the service's farm")(
        "farm-key", farm_key_value(f->key_file), "with --service: seal requests with this key")(
        "service-timeout", po::value(&f->service_timeout)->default_value(f->service_timeout),
        "[s] with --service: wait this long for each reply, beyond the time limit");
    add_planner_flags(o, f->planner);
  };
  command.run = [f](const CommandLine& line) { return run_execute(*f, line); };
  return run_command(command, args);
}

}  // namespace sda::cli
