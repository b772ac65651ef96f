// One removal in a container of N objects (2, 4, 6, 8, 12, 24) on each engine (0 Simbody,
// 1 MuJoCo): wall time, simulated time, real-time factor, integrator steps and peak memory. Run
// each size and engine in its own process (scripts/bench-worker) so that peak RSS is theirs alone.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <sstream>

#include "common/scene/scene_loader.h"
#include "common/search/perceived_configuration.h"
#include "worker/engines/engines.h"

namespace {

// Two-high stacks of 0.4 × 0.3 × 0.3 m cartons against the back wall, and every third object a
// can (r 4 cm, 12 cm) on the floor in front of them, as in a half-unloaded container. N = 6 is
// the notes' scene: 4 cartons, 2 cans.
std::string container_scene(int n) {
  const int cans = n / 3, cartons = n - cans;
  const int columns = (cartons + 1) / 2;
  std::ostringstream y;
  y << "name: container-" << n << "\nenvironment:\n"
    << "  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}\n"
    << "  - {name: back_wall, plane: {normal: [-1, 0, 0], offset: -0.85}}\n"
    << "workspace: {min: [-0.3, -1.5, -0.02], max: [0.9, 1.5, 1.5]}\naccess: {direction: [-1, 0, 0]}\nobjects:\n";
  for (int i = 0; i < cartons; ++i) {
    const double col = i / 2 - (columns - 1) / 2.0;
    y << "  - {name: carton" << i << ", box: {size: [0.4, 0.3, 0.3]}, mass: 3, pose: {xyz: [0.6, " << col * 0.32 << ", "
      << 0.15 + 0.3 * (i % 2) << "]}}\n";
  }
  for (int i = 0; i < cans; ++i)
    y << "  - {name: can" << i << ", cylinder: {radius: 0.04, length: 0.12}, mass: 0.4, pose: {xyz: [0.3, "
      << (i - (cans - 1) / 2.0) * 0.2 + 0.1 << ", 0.06]}}\n";
  return y.str();
}

void BM_Removal(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto engine = state.range(1) == 0 ? sda::EngineKind::simbody : sda::EngineKind::mujoco;
  const sda::Scene scene = sda::parse_scene(container_scene(n), "container", ".");
  const auto simulator = sda::make_simulator(engine, scene);
  const sda::Outcome settled = simulator->settle(sda::perceived_configuration(scene));
  sda::Job job;
  job.configuration = settled.child;
  job.active = scene.object_index("carton1");  // the top carton of the first stack
  job.engine = engine;
  sda::Outcome out;
  for (auto _ : state) out = simulator->simulate(job);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["simulated_s"] = out.stats.simulated_time;
  state.counters["wall_s"] = out.stats.wall_time;
  state.counters["real_time_factor"] = out.stats.simulated_time / out.stats.wall_time;
  state.counters["steps"] = static_cast<double>(out.stats.steps);
  state.counters["peak_rss_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
  state.counters["c_w"] = out.costs.weighted_swept_volume;
  state.SetLabel(std::string(sda::to_string(out.status)));
}

BENCHMARK(BM_Removal)
    ->ArgsProduct({{2, 4, 6, 8, 12, 24}, {0, 1}})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
