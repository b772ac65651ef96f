// swept_volume of a box and of a 2,000-corner mesh over 400 poses (one object's trajectory at
// 100 Hz for 4 s), the fast support-point hull beside the exact one.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "common/costs/swept_volume.h"
#include "common/scene/shape.h"

namespace {

using sda::Pose;

// 400 poses of an object that slides, lifts and turns 90° about a tilted axis.
std::vector<Pose> trajectory() {
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, 0.2, 1).normalized();
  std::vector<Pose> poses;
  for (int i = 0; i < 400; ++i) {
    const double s = i / 399.0;
    Pose p;
    p.position = {0.4 * s, 0.05 * std::sin(6 * s), 0.1 * s * s};
    p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2 * s, axis));
    poses.push_back(p);
  }
  return poses;
}

// 2,000 points on an ellipsoid (a convex product such as a bottle or a bag): every one a hull
// corner, the worst case for the generator.
std::vector<Eigen::Vector3d> mesh_corners() {
  std::mt19937 rng(42);
  std::normal_distribution<double> g;
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d d = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    pts.emplace_back(0.12 * d.x(), 0.08 * d.y(), 0.05 * d.z());
  }
  return pts;
}

void run(benchmark::State& state, const std::vector<Eigen::Vector3d>& points, bool exact) {
  const sda::SweepGenerator generator(points);
  const auto poses = trajectory();
  double v = 0;
  for (auto _ : state) {
    v = exact ? sda::swept_volume_exact(generator, poses, &sda::kPaperPoseWeights)
              : sda::swept_volume(generator, poses, &sda::kPaperPoseWeights);
    benchmark::DoNotOptimize(v);
  }
  state.counters["corners"] = static_cast<double>(generator.vertices().size());
  state.counters["c_w"] = v;
}

void BM_SweptVolume_Box(benchmark::State& s) { run(s, sda::hull_points(sda::BoxShape{{0.4, 0.3, 0.3}}), false); }
void BM_SweptVolume_Mesh2000(benchmark::State& s) { run(s, mesh_corners(), false); }
void BM_SweptVolumeExact_Box(benchmark::State& s) { run(s, sda::hull_points(sda::BoxShape{{0.4, 0.3, 0.3}}), true); }
void BM_SweptVolumeExact_Mesh2000(benchmark::State& s) { run(s, mesh_corners(), true); }

BENCHMARK(BM_SweptVolume_Box)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SweptVolume_Mesh2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SweptVolumeExact_Box)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SweptVolumeExact_Mesh2000)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
