// sda-coordinator SCENE: plan on a farm of sda-worker processes (ZeroMQ work plane, LCM control plane).
#include <unistd.h>

#include <ctime>
#include <fstream>
#include <iostream>
#include <memory>

#include "apps/cli/command.h"
#include "apps/cli/farm_key_flag.h"
#include "apps/cli/lcm_url.h"
#include "apps/cli/loopback.h"
#include "apps/cli/plan_piles.h"
#include "apps/cli/plan_run.h"
#include "apps/cli/planner_flags.h"
#include "common/farm/lcm_bus.h"
#include "common/farm/scene_bundle.h"
#include "coordinator/farm/farm_coordinator.h"
#include "worker/simulation/pile_dispatcher.h"

namespace po = boost::program_options;
using namespace sda;

namespace {

struct CoordinatorFlags {
  std::string url, report, warm;
  cli::PlannerFlags planner;
  FarmCoordinatorSettings farm;
  std::optional<std::string> key_file;  // --farm-key, when given
};

void add_coordinator_flags(po::options_description& o, CoordinatorFlags& f) {
  o.add_options()("lcm-url", po::value(&f.url), "control plane (default: $LCM_DEFAULT_URL, else udpm multicast)")(
      "bind", po::value(&f.farm.bind)->default_value(f.farm.bind), "work endpoint to bind (ZeroMQ)")(
      "advertise", po::value(&f.farm.advertise),
      "work endpoint workers are told (default: --bind with this host's address)")(
      "farm-id", po::value(&f.farm.work.farm_id)->default_value(f.farm.work.farm_id),
      "farm to serve; other farms are ignored")("plan-id", po::value(&f.farm.work.plan_id),
                                                "plan id (default: scene name and time)")(
      "lease", po::value(&f.farm.work.job_deadline)->default_value(f.farm.work.job_deadline),
      "[s] a job out longer is given to another worker")(
      "worker-timeout", po::value(&f.farm.work.worker_silence)->default_value(f.farm.work.worker_silence),
      "[s] a worker not heard from for this long is gone; its jobs are redone")(
      "farm-key", cli::farm_key_value(f.key_file),
      "authenticate the farm with this key (sda farm keygen; default: $SDA_FARM_KEY, else none)")(
      "report", po::value(&f.report), "write the full JSON report to this file")(
      "warm-start", po::value(&f.warm),
      "an lcm-logger log of an earlier run: reuse its outcomes, simulate nothing logged");
  cli::add_planner_flags(o, f.planner);
}

// The control plane, authenticated with the farm key if there is one; a warning where there
// is none and the farm can be reached from elsewhere.
std::unique_ptr<LcmBus> control_plane(CoordinatorFlags& f) {
  auto bus = std::make_unique<LcmBus>(cli::lcm_url(f.url));
  f.farm.work.key = farm_key_from(f.key_file);
  if (f.farm.work.key)
    bus->authenticate_with(*f.farm.work.key);
  else if (!cli::is_loopback(f.farm.bind) || !cli::lcm_heard_only_here(bus->url()))
    std::cerr << "sda-coordinator: warning: no farm key. Anyone who reaches " << f.farm.bind
              << " can take jobs, read the scene and return invented costs, and anyone on " << bus->url()
              << " can send bounds (docs/security.md)\n";
  return bus;
}

void print_farm_counts(const FarmCoordinator& coordinator, const LcmBus& bus, bool keyed) {
  const WorkPlaneCounters c = coordinator.counters();
  std::cout << "work plane: " << c.jobs_sent << " jobs sent, " << c.outcomes << " outcomes, " << c.requeued
            << " redone, " << c.abandoned << " abandoned at the stop, " << c.duplicates << " duplicate, " << c.stale
            << " stale, " << c.foreign << " foreign, " << c.malformed << " malformed, " << c.not_leased
            << " from a worker not leased the job, " << c.implausible << " implausible, " << c.other_engine
            << " work requests from workers of another engine, " << c.connections_closed
            << " connections closed (a worker that left, or a frame over 16 MB)";
  if (keyed) std::cout << ", " << c.handshakes_refused << " CURVE handshakes refused";
  std::cout << "\n";
  if (bus.unauthenticated() || keyed)
    std::cout << "control plane: " << bus.unauthenticated() << " messages without the farm key's tag ignored"
              << (bus.unauthenticated() ? " (" + bus.refusals_text() + ")" : std::string()) << "\n";
  if (bus.overflowed())
    std::cout << "control plane: " << bus.overflowed() << " messages dropped with the inbox full (a flood)\n";
  if (bus.dropped()) std::cout << "control plane: " << bus.dropped() << " LCM messages dropped (SDA_TEST_LCM_DROP)\n";
}

// The plan, by independent piles with --piles: each pile's jobs go to the workers with the
// other piles as their context, certified on their way back.
Plan plan_on_farm(FarmCoordinator& coordinator, const cli::PlanRun& run, const Configuration& root, std::string& note) {
  const auto search_pile = [&](const Configuration& pile_root, const Configuration& others,
                               const PlannerSettings& settings, int pile, std::string& breach) {
    PileDispatcher through(coordinator.work_plane(), run.scene, others);
    Plan plan = coordinator.plan_part(pile_root, through, settings, "pile-" + std::to_string(pile + 1));
    breach = through.breach();
    return plan;
  };
  Plan plan = cli::plan_by_piles(
      run, root, search_pile, [&] { return coordinator.plan(root); }, note);
  if (!plan.piles.empty()) coordinator.publish_plan(plan);  // the whole published its own
  return plan;
}

int coordinate(CoordinatorFlags& f, const cli::CommandLine& line) {
  cli::refuse_virtual_farm(f.planner, "sda-coordinator");
  if (!f.planner.set.empty())
    throw cli::UsageError(
        "--set runs in one process only: a farm's workers simulate with the scene's own settings. Write them "
        "into the scene as settled_settings (docs/scene-format.md), which the workers receive with it");
  cli::PlanRun run(line.vm["scene"].as<std::string>(), line.vm, f.planner);
  if (run.engine_choice() == EngineChoice::both)
    throw cli::UsageError("--engine both runs in sda plan only: a farm's plan has one engine (docs/farm.md)");
  run.settings.interrupt = &cli::stop_on_signals();
  f.farm.work.engine = run.settings.engine;
  if (f.farm.work.plan_id.empty()) f.farm.work.plan_id = run.scene.name + "-" + std::to_string(std::time(nullptr));
  const Outcome settled = run.settle_root();  // the root settles here; the workers do the rest
  const std::unique_ptr<LcmBus> bus = control_plane(f);
  ZmqContext context;
  FarmCoordinator coordinator(context, *bus, run.scene, bundle_scene(run.file, run.scene), run.settings, f.farm);
  if (!f.warm.empty()) {
    const WarmStart w = coordinator.warm_start(f.warm);
    std::cerr << "sda-coordinator: warm start from " << f.warm << ": " << w.entries << " outcomes of this scene, "
              << w.other_scenes << " of other scenes ignored, " << w.malformed << " malformed, " << w.unauthenticated
              << " without the farm key's tag\n";
  }
  std::cerr << "sda-coordinator: plan " << f.farm.work.plan_id << " of farm " << f.farm.work.farm_id << ", work at "
            << coordinator.advertised_endpoint() << ", control plane " << bus->url() << "\n";
  std::string piles_note;
  const Plan plan = plan_on_farm(coordinator, run, settled.child, piles_note);
  ReportContext context_info = run.report_context(cli::command_line(line.name, line.args), 0, settled);
  context_info.refused = coordinator.refusals();
  write_plan_outputs(run, plan, context_info, {f.report, ""}, std::cout);
  std::cout << piles_note;
  print_farm_counts(coordinator, *bus, f.farm.work.key.has_value());
  return cli::plan_exit_code(plan);
}

}  // namespace

int main(int argc, char** argv) {
  auto f = std::make_shared<CoordinatorFlags>();
  cli::Command command{"sda-coordinator", "sda-coordinator SCENE", "plan on a farm of sda-worker processes", "scene"};
  command.missing = "expected a SCENE";
  command.notes =
      "\nexit codes: 0 a plan was found (optimal, or within --gap), 1 none without an infinite-cost step,\n"
      "2 error, 3 stopped by --time-limit or a signal (the best so far, with its proven gap)\n";
  command.options = [f](po::options_description& o) { add_coordinator_flags(o, *f); };
  command.run = [f](const cli::CommandLine& line) { return coordinate(*f, line); };
  return cli::run_command(command, std::vector<std::string>(argv + 1, argv + argc));
}
