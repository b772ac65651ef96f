// sda-worker: simulate jobs for sda-coordinator processes until stopped (SIGINT, SIGTERM).
#include <boost/program_options.hpp>
#include <csignal>
#include <iostream>
#include <thread>

#include "apps/cli/engine_flag.h"
#include "apps/cli/exit_codes.h"
#include "apps/cli/farm_key_flag.h"
#include "apps/cli/lcm_url.h"
#include "apps/cli/loopback.h"
#include "apps/cli/run_guarded.h"
#include "common/search/sampling_simulator.h"
#include "worker/engines/engines.h"
#include "worker/farm/worker_process.h"
#include "worker/simulation/local_simulator.h"
#include "worker/synthetic/synthetic_simulator.h"

namespace po = boost::program_options;
using namespace sda;

namespace {
std::atomic<bool> stop{false};
void on_signal(int) { stop = true; }
}  // namespace

int main(int argc, char** argv) {
  std::string url, engine = "simbody";
  double synthetic_ms = 0;
  WorkerProcessSettings s;
  s.worker.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::optional<std::string> key_file;  // --farm-key, when given
  po::options_description options("sda-worker — simulate jobs for sda-coordinator processes until stopped");
  options.add_options()("help,h", "print this help")("lcm-url", po::value(&url),
                                                     "control plane (default: $LCM_DEFAULT_URL, else udpm multicast)")(
      "coordinator", po::value(&s.coordinator), "work endpoint to connect to (default: discover from heartbeats)")(
      "threads", po::value(&s.worker.threads)->default_value(s.worker.threads), "simulations at once (default: cores)")(
      "farm-id", po::value(&s.worker.farm_id)->default_value(s.worker.farm_id), "farm to work for")(
      "engine", po::value(&engine)->default_value(engine), cli::kEngineHelp)(
      "worker-id", po::value(&s.worker.worker_id), "unique name (default: host:pid:worker)")(
      "farm-key", cli::farm_key_value(key_file), "the farm's key (sda farm keygen; default: $SDA_FARM_KEY, else none)")(
      "synthetic", po::value(&synthetic_ms), "[ms] fake simulations of this duration, for benchmarks of the farm");
  po::variables_map vm;
  try {
    po::store(po::parse_command_line(argc, argv, options), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "sda-worker: " << e.what() << "\n" << options;
    return cli::kExitError;
  }
  if (vm.count("help")) {
    std::cout << options;
    return cli::kExitOk;
  }
  if (s.worker.threads < 1 || synthetic_ms < 0) {
    std::cerr << "sda-worker: --threads must be at least 1 and --synthetic not negative\n";
    return cli::kExitError;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  return cli::run_guarded("sda-worker", [&] {
    LcmBus bus(cli::lcm_url(url));
    s.worker.key = farm_key_from(key_file);
    if (s.worker.key)
      bus.authenticate_with(*s.worker.key);
    else if (!cli::lcm_heard_only_here(bus.url()) || (!s.coordinator.empty() && !cli::is_loopback(s.coordinator)))
      std::cerr << "sda-worker: warning: no farm key. Any process that reaches this worker's network can give it "
                   "work and bounds, and whoever it works for learns its results (docs/security.md)\n";
    ZmqContext context;
    // Jobs of a robust plan carry their sampling; the wrapper runs their samples.
    s.worker.engine = cli::engine_from_flag(engine);
    SimulatorFactory factory = [&s](const Scene& scene) {
      std::unique_ptr<EngineSimulator> physics = make_simulator(s.worker.engine, scene);
      const SimulationSettings settings = physics->settings();
      return std::make_unique<SamplingSimulator>(std::make_unique<LocalWhenAsked>(scene, std::move(physics), settings));
    };
    if (vm.count("synthetic"))
      factory = [synthetic_ms](const Scene&) {
        return std::make_unique<SyntheticSimulator>(1, 0.1, synthetic_ms / 1000);
      };
    WorkerProcess worker(context, bus, s, factory);
    std::cerr << "sda-worker: " << s.worker.threads << " threads, " << engine << ", farm " << s.worker.farm_id << ", "
              << (s.coordinator.empty() ? "discovering coordinators on " + bus.url() : "working for " + s.coordinator)
              << "\n";
    worker.run(stop);
    std::cerr << "sda-worker: stopped after " << worker.jobs() << " jobs run for " << worker.coordinators().size()
              << " coordinator(s)\n";
    const WorkerProcess::Refused r = worker.refused();
    std::cerr << "sda-worker: refused " << r.lcm_malformed << " malformed LCM messages, " << r.unauthenticated
              << " LCM messages without the farm key's tag, " << r.lcm_overflowed
              << " LCM messages over the inbox's bound (a flood), " << r.work_malformed
              << " malformed work-plane frames, " << r.bad_endpoints << " unusable coordinator endpoints; "
              << r.work_loop_failures << " work loops restarted\n";
    if (bus.dropped()) std::cerr << "sda-worker: " << bus.dropped() << " LCM messages dropped (SDA_TEST_LCM_DROP)\n";
    return cli::kExitOk;
  });
}
