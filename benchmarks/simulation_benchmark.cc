// One removal in a container of N objects (2, 4, 6, 8, 12, 24) on each engine (0 Simbody,
// 1 MuJoCo): wall time, simulated time, real-time factor, integrator steps and peak memory. Run
// each size and engine in its own process (scripts/bench-worker) so that peak RSS is theirs alone.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include "benchmarks/container_scene.h"
#include "common/scene/scene_loader.h"
#include "common/search/perceived_configuration.h"
#include "worker/engines/engines.h"

namespace {

void BM_Removal(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto engine = state.range(1) == 0 ? sda::EngineKind::simbody : sda::EngineKind::mujoco;
  const sda::Scene scene = sda::parse_scene(sda::container_scene(n), "container", ".");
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
