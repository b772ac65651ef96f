// sda-coordinator SCENE: plan on a farm of sda-worker processes (ZeroMQ work plane, LCM control plane).
#include <unistd.h>

#include <boost/program_options.hpp>

#include <ctime>
#include <fstream>
#include <iostream>

#include "apps/cli/farm_key_flag.h"
#include "apps/cli/lcm_url.h"
#include "apps/cli/loopback.h"
#include "apps/cli/plan_run.h"
#include "apps/cli/planner_flags.h"
#include "apps/cli/run_guarded.h"
#include "apps/cli/scene_arguments.h"
#include "common/farm/lcm_bus.h"
#include "common/farm/scene_bundle.h"
#include "coordinator/farm/farm_coordinator.h"

namespace po = boost::program_options;
using namespace sda;

int main(int argc, char** argv) {
  std::string url, report, warm;
  cli::PlannerFlags flags;
  FarmCoordinatorSettings farm;
  std::optional<std::string> key_file;  // --farm-key, when given
  po::options_description options("sda-coordinator SCENE — plan on a farm of sda-worker processes");
  options.add_options()("help,h", "print this help")("lcm-url", po::value(&url),
                                                     "control plane (default: $LCM_DEFAULT_URL, else udpm multicast)")(
      "bind", po::value(&farm.bind)->default_value(farm.bind), "work endpoint to bind (ZeroMQ)")(
      "advertise", po::value(&farm.advertise),
      "work endpoint workers are told (default: --bind with this host's address)")(
      "farm-id", po::value(&farm.work.farm_id)->default_value(farm.work.farm_id),
      "farm to serve; other farms are ignored")("plan-id", po::value(&farm.work.plan_id),
                                                "plan id (default: scene name and time)")(
      "lease", po::value(&farm.work.job_deadline)->default_value(farm.work.job_deadline),
      "[s] a job out longer is given to another worker")(
      "worker-timeout", po::value(&farm.work.worker_silence)->default_value(farm.work.worker_silence),
      "[s] a worker not heard from for this long is gone; its jobs are redone")(
      "farm-key", cli::farm_key_value(key_file),
      "authenticate the farm with this key (sda farm keygen; default: $SDA_FARM_KEY, else none)")(
      "report", po::value(&report), "write the full JSON report to this file")(
      "warm-start", po::value(&warm),
      "an lcm-logger log of an earlier run: reuse its outcomes, simulate nothing logged");
  cli::add_planner_flags(options, flags);
  po::variables_map vm;
  try {
    vm = cli::parse_scene_arguments(std::vector<std::string>(argv + 1, argv + argc), options);
  } catch (const po::error& e) {
    std::cerr << "sda-coordinator: " << e.what() << "\n" << options;
    return cli::kExitError;
  }
  if (vm.count("help")) {
    std::cout << options
              << "\nexit codes: 0 a plan was found (optimal, or within --gap), 1 none without an infinite-cost step,\n"
                 "2 error, 3 stopped by --time-limit or a signal (the best so far, with its proven gap)\n";
    return cli::kExitOk;
  }
  if (!vm.count("scene")) {
    std::cerr << "sda-coordinator: expected a SCENE\n" << options;
    return cli::kExitError;
  }
  const std::vector<std::string> args(argv + 1, argv + argc);
  return cli::run_guarded("sda-coordinator", [&] {
    if (flags.independent_piles)
      throw cli::UsageError("--piles runs in sda plan only: jobs on the wire carry no context for the other piles yet");
    if (cli::engine_choice(flags) == EngineChoice::both)
      throw cli::UsageError("--engine both runs in sda plan only: a farm's plan has one engine (docs/farm.md)");
    cli::refuse_virtual_farm(flags, "sda-coordinator");
    cli::PlanRun run(vm["scene"].as<std::string>(), vm, flags);
    run.settings.interrupt = &cli::stop_on_signals();
    farm.work.engine = run.settings.engine;
    if (farm.work.plan_id.empty()) farm.work.plan_id = run.scene.name + "-" + std::to_string(std::time(nullptr));
    const Outcome settled = run.settle_root();  // the root settles here; the workers do the rest
    LcmBus bus(cli::lcm_url(url));
    farm.work.key = farm_key_from(key_file);
    if (farm.work.key)
      bus.authenticate_with(*farm.work.key);
    else if (!cli::is_loopback(farm.bind) || !cli::lcm_heard_only_here(bus.url()))
      std::cerr << "sda-coordinator: warning: no farm key. Anyone who reaches " << farm.bind
                << " can take jobs, read the scene and return invented costs, and anyone on " << bus.url()
                << " can send bounds (docs/security.md)\n";
    ZmqContext context;
    FarmCoordinator coordinator(context, bus, run.scene, bundle_scene(run.file, run.scene), run.settings, farm);
    if (!warm.empty()) {
      const WarmStart w = coordinator.warm_start(warm);
      std::cerr << "sda-coordinator: warm start from " << warm << ": " << w.entries << " outcomes of this scene, "
                << w.other_scenes << " of other scenes ignored, " << w.malformed << " malformed, " << w.unauthenticated
                << " without the farm key's tag\n";
    }
    std::cerr << "sda-coordinator: plan " << farm.work.plan_id << " of farm " << farm.work.farm_id << ", work at "
              << coordinator.advertised_endpoint() << ", control plane " << bus.url() << "\n";
    const Plan plan = coordinator.plan(settled.child);
    ReportContext context_info = run.report_context(cli::command_line("sda-coordinator", args), 0, settled);
    context_info.refused = coordinator.refusals();
    write_plan_outputs(run, plan, context_info, {report, ""}, std::cout);
    const WorkPlaneCounters c = coordinator.counters();
    std::cout << "work plane: " << c.jobs_sent << " jobs sent, " << c.outcomes << " outcomes, " << c.requeued
              << " redone, " << c.abandoned << " abandoned at the stop, " << c.duplicates << " duplicate, " << c.stale
              << " stale, " << c.foreign << " foreign, " << c.malformed << " malformed, " << c.not_leased
              << " from a worker not leased the job, " << c.implausible << " implausible, " << c.other_engine
              << " work requests from workers of another engine, " << c.connections_closed
              << " connections closed (a worker that left, or a frame over 16 MB)";
    if (farm.work.key) std::cout << ", " << c.handshakes_refused << " CURVE handshakes refused";
    std::cout << "\n";
    if (bus.unauthenticated() || farm.work.key) {
      std::cout << "control plane: " << bus.unauthenticated() << " messages without the farm key's tag ignored"
                << (bus.unauthenticated() ? " (" + bus.refusals_text() + ")" : std::string()) << "\n";
    }
    if (bus.overflowed())
      std::cout << "control plane: " << bus.overflowed() << " messages dropped with the inbox full (a flood)\n";
    if (bus.dropped()) std::cout << "control plane: " << bus.dropped() << " LCM messages dropped (SDA_TEST_LCM_DROP)\n";
    return cli::plan_exit_code(plan);
  });
}
