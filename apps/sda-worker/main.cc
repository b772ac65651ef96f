// sda-worker: simulate jobs for sda-coordinator processes until stopped (SIGINT, SIGTERM).
#include <csignal>
#include <iostream>
#include <memory>

#include "apps/cli/command.h"
#include "apps/cli/engine_flag.h"
#include "apps/cli/exit_codes.h"
#include "apps/cli/farm_key_flag.h"
#include "apps/cli/lcm_url.h"
#include "apps/cli/loopback.h"
#include "apps/cli/usage_error.h"
#include "apps/cli/workers_flag.h"
#include "worker/engines/simulator_stack.h"
#include "worker/farm/worker_process.h"
#include "worker/synthetic/synthetic_simulator.h"

namespace po = boost::program_options;
using namespace sda;

namespace {
std::atomic<bool> stop{false};
void on_signal(int) { stop = true; }

struct WorkerFlags {
  std::string url, engine = "simbody";
  double synthetic_ms = 0;
  bool synthetic = false;
  WorkerProcessSettings process;
  std::optional<std::string> key_file;  // --farm-key, when given
};

void add_worker_flags(po::options_description& o, WorkerFlags& f) {
  WorkerProcessSettings& s = f.process;
  s.worker.threads = cli::core_count();
  o.add_options()("lcm-url", po::value(&f.url), "control plane (default: $LCM_DEFAULT_URL, else udpm multicast)")(
      "coordinator", po::value(&s.coordinator), "work endpoint to connect to (default: discover from heartbeats)")(
      "threads", po::value(&s.worker.threads)->default_value(s.worker.threads), "simulations at once (default: cores)")(
      "farm-id", po::value(&s.worker.farm_id)->default_value(s.worker.farm_id), "farm to work for")(
      "engine", po::value(&f.engine)->default_value(f.engine), cli::kEngineHelp)(
      "worker-id", po::value(&s.worker.worker_id), "unique name (default: host:pid:worker)")(
      "farm-key", cli::farm_key_value(f.key_file),
      "the farm's key (sda farm keygen; default: $SDA_FARM_KEY, else none)")(
      "synthetic", po::value(&f.synthetic_ms)->notifier([&f](double) { f.synthetic = true; }),
      "[ms] fake simulations of this duration, for benchmarks of the farm");
}

// Jobs of a robust plan carry their sampling; the wrapper runs their samples. With --synthetic,
// a simulator without physics.
SimulatorFactory simulator_factory(const WorkerFlags& f) {
  if (f.synthetic)
    return [ms = f.synthetic_ms](const Scene&) { return std::make_unique<SyntheticSimulator>(1, 0.1, ms / 1000); };
  return [engine = f.process.worker.engine](const Scene& scene) {
    // The settings the scene's poses rest under (its settled_settings) go with its bundle.
    return std::make_unique<SimulatorStack>(scene, engine_choice_of(engine), 0, settings_for(scene));
  };
}

void print_refusals(const WorkerProcess& worker, const LcmBus& bus) {
  std::cerr << "sda-worker: stopped after " << worker.jobs() << " jobs run for " << worker.coordinators().size()
            << " coordinator(s)\n";
  const WorkerProcess::Refused r = worker.refused();
  std::cerr << "sda-worker: refused " << r.lcm_malformed << " malformed LCM messages, " << r.unauthenticated
            << " LCM messages without the farm key's tag, " << r.lcm_overflowed
            << " LCM messages over the inbox's bound (a flood), " << r.work_malformed
            << " malformed work-plane frames, " << r.bad_endpoints << " unusable coordinator endpoints; "
            << r.work_loop_failures << " work loops restarted\n";
  if (bus.dropped()) std::cerr << "sda-worker: " << bus.dropped() << " LCM messages dropped (SDA_TEST_LCM_DROP)\n";
}

int work(WorkerFlags& f) {
  WorkerProcessSettings& s = f.process;
  if (s.worker.threads < 1 || f.synthetic_ms < 0)
    throw cli::UsageError("--threads must be at least 1 and --synthetic not negative");
  s.worker.engine = cli::engine_from_flag(f.engine);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  LcmBus bus(cli::lcm_url(f.url));
  s.worker.key = farm_key_from(f.key_file);
  if (s.worker.key)
    bus.authenticate_with(*s.worker.key);
  else if (!cli::lcm_heard_only_here(bus.url()) || (!s.coordinator.empty() && !cli::is_loopback(s.coordinator)))
    std::cerr << "sda-worker: warning: no farm key. Any process that reaches this worker's network can give it "
                 "work and bounds, and whoever it works for learns its results (docs/security.md)\n";
  ZmqContext context;
  WorkerProcess worker(context, bus, s, simulator_factory(f));
  std::cerr << "sda-worker: " << s.worker.threads << " threads, " << f.engine << ", farm " << s.worker.farm_id << ", "
            << (s.coordinator.empty() ? "discovering coordinators on " + bus.url() : "working for " + s.coordinator)
            << "\n";
  worker.run(stop);
  print_refusals(worker, bus);
  return cli::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  auto f = std::make_shared<WorkerFlags>();
  cli::Command command{"sda-worker", "sda-worker", "simulate jobs for sda-coordinator processes until stopped"};
  command.options = [f](po::options_description& o) { add_worker_flags(o, *f); };
  command.run = [f](const cli::CommandLine&) { return work(*f); };
  return cli::run_command(command, std::vector<std::string>(argv + 1, argv + argc));
}
