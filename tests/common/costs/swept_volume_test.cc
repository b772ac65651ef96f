// Tests common/costs/swept_volume.h: the support-direction hull against the exact CGAL hull, the
// incremental accumulator, and the pose weighting of c_w.
#include "common/costs/swept_volume.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/scene/shape.h"

namespace sda {
namespace {

// A tumbling, drifting object: smooth rotation about a tilted axis plus a curved translation.
std::vector<Pose> tumbling(int n, double turns, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
  const Eigen::Vector3d drift(0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng));
  std::vector<Pose> poses;
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / (n - 1);
    Pose p;
    p.position = drift * s + Eigen::Vector3d(0, 0.05 * std::sin(3 * s), 0);
    p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(2 * M_PI * turns * s, axis));
    poses.push_back(p);
  }
  return poses;
}

std::vector<Eigen::Vector3d> ellipsoid_points(int n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d d = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    pts.emplace_back(0.10 * d.x(), 0.06 * d.y(), 0.03 * d.z());
  }
  return pts;
}

struct Case {
  const char* name;
  std::vector<Eigen::Vector3d> points;
  double tolerance;  // relative, below the exact hull
};

std::vector<Case> shapes() {
  // The tolerance is the worst measured over these cases (3.0 %, ellipsoid), rounded up.
  return {{"box", hull_points(BoxShape{Eigen::Vector3d(0.4, 0.3, 0.2)}), 0.035},
          {"can", hull_points(CylinderShape{0.04, 0.12}), 0.035},
          {"ellipsoid mesh", ellipsoid_points(300, 7), 0.035}};
}

TEST(SweptVolume, FastPathStaysCloseToTheExactHull) {
  // The support-point hull is inside the exact one (every point it uses is an input point), so
  // it can only under-estimate. 600 poses put even the box's 8 corners (4,800 points) past
  // kExactSweepPoints, so every case runs the support path, not the exact one it is compared with.
  constexpr int kPoses = 600;
  for (const Case& c : shapes()) {
    const SweepGenerator generator(c.points);
    ASSERT_GT(generator.vertices().size() * kPoses, kExactSweepPoints) << c.name;
    for (std::uint32_t seed : {1u, 2u, 3u}) {
      for (double turns : {0.05, 0.25, 1.0}) {
        const auto poses = tumbling(kPoses, turns, seed);
        const double exact = swept_volume_exact(generator, poses);
        const double fast = swept_volume(generator, poses);
        EXPECT_LE(fast, exact * (1 + 1e-9)) << c.name;
        EXPECT_NEAR(fast / exact, 1.0, c.tolerance) << c.name << " seed " << seed << " turns " << turns;
        const double exact_w = swept_volume_exact(generator, poses, &kPaperPoseWeights);
        EXPECT_NEAR(swept_volume(generator, poses, &kPaperPoseWeights) / exact_w, 1.0, c.tolerance) << c.name;
      }
    }
  }
}

TEST(SweptVolume, WithinTheExactBudgetTheResultIsTheExactHull) {
  // 120 poses × 8 box corners = 960 points: the exact path, which must agree with the reference
  // to rounding; the support path would fall short of it by a measurable fraction.
  const SweepGenerator generator(hull_points(BoxShape{Eigen::Vector3d(0.4, 0.3, 0.2)}));
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    const auto poses = tumbling(120, 0.25, seed);
    EXPECT_NEAR(swept_volume(generator, poses) / swept_volume_exact(generator, poses), 1.0, 1e-9);
  }
}

TEST(SweptVolume, AccumulatorGrowsMonotonicallyAndMatchesTheBatch) {
  // 80 poses × 128 corners: past the exact budget after 32 poses, so both paths and the
  // switch between them are exercised.
  const SweepGenerator generator(hull_points(CylinderShape{0.05, 0.3}));
  const auto poses = tumbling(80, 0.3, 11);
  SweptVolumeAccumulator acc(generator, &kPaperPoseWeights);
  double previous = 1;
  for (const Pose& p : poses) {
    acc.add(p);
    // The set of support points only ever reaches farther, so the hull only grows.
    EXPECT_GE(acc.ratio(), previous - 1e-12);
    previous = acc.ratio();
  }
  EXPECT_EQ(acc.ratio(), swept_volume(generator, poses, &kPaperPoseWeights));
  EXPECT_GT(acc.ratio(), 1.5);
}

TEST(SweptVolume, RestingJitterBelowTheResolutionIsIgnored) {
  // Micrometre creep of a resting object must not count as motion.
  const SweepGenerator generator(hull_points(BoxShape{Eigen::Vector3d(0.4, 0.3, 0.2)}));
  std::vector<Pose> poses(200);
  for (int i = 0; i < 200; ++i) poses[i].position = {1e-6 * (i % 3), -1e-6 * (i % 2), 0};
  EXPECT_EQ(swept_volume(generator, poses), 1.0);
}

TEST(SweptVolume, HillClimbFindsTheFarthestCorner) {
  const SweepGenerator generator(ellipsoid_points(500, 3));
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d d(g(rng), g(rng), g(rng));
    double best = -INFINITY;
    for (const auto& v : generator.vertices()) best = std::max(best, v.dot(d));
    const int found = generator.support_vertex(d, static_cast<int>(rng() % generator.vertices().size()));
    EXPECT_NEAR(generator.vertices()[found].dot(d), best, 1e-15);
  }
}

TEST(SweptVolume, RotationWeightScalesTheAngle) {
  // With yaw weight 2, poses at 0° and 30° are swept like 0° and 60° unweighted.
  const SweepGenerator generator(hull_points(BoxShape{Eigen::Vector3d(2, 1, 1)}));
  const PoseWeights double_yaw{1, 1, 1, 1, 1, 2};
  std::vector<Pose> weighted(2), plain(2);
  weighted[1].orientation = quaternion_from_rpy({0, 0, deg_to_rad(30)});
  plain[1].orientation = quaternion_from_rpy({0, 0, deg_to_rad(60)});
  EXPECT_NEAR(swept_volume(generator, weighted, &double_yaw), swept_volume(generator, plain), 1e-9);
}

TEST(SweptVolume, AnglesAreUnwrappedAlongTheTrajectory) {
  // A full turn in 10° steps with yaw weight ½ must sweep like half a turn in 5° steps. Without
  // unwrapping, yaw jumps from +180° to −180° and the weighted poses fold back.
  const SweepGenerator generator(hull_points(BoxShape{Eigen::Vector3d(2, 1, 1)}));
  const PoseWeights half_yaw{1, 1, 1, 1, 1, 0.5};
  std::vector<Pose> full, half;
  for (int i = 0; i <= 36; ++i) {
    Pose a, b;
    a.position = b.position = {0.02 * i, 0, 0};
    a.orientation = quaternion_from_rpy({0, 0, deg_to_rad(10.0 * i)});
    b.orientation = quaternion_from_rpy({0, 0, deg_to_rad(5.0 * i)});
    full.push_back(a);
    half.push_back(b);
  }
  EXPECT_NEAR(swept_volume_exact(generator, full, &half_yaw), swept_volume_exact(generator, half), 1e-9);
}

TEST(SweptVolume, FlatPointsAreRejected) {
  EXPECT_THROW(SweepGenerator({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}), std::invalid_argument);
}

}  // namespace
}  // namespace sda
