// Tests common/costs/costs.h: the paper's four costs on motions whose answers are worked out by hand.
#include "common/costs/costs.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/costs/cost_tracker.h"
#include "common/scene/shape.h"

namespace sda {
namespace {

const BoxShape kUnitCube{Eigen::Vector3d::Ones()};
constexpr PoseWeights kUnweighted{1, 1, 1, 1, 1, 1};

std::vector<Pose> straight_line(const Eigen::Vector3d& to, int steps) {
  std::vector<Pose> poses;
  for (int i = 0; i <= steps; ++i) {
    Pose p;
    p.position = to * (static_cast<double>(i) / steps);
    poses.push_back(p);
  }
  return poses;
}

TEST(Costs, CubeMovedAlongXSweepsOnePlusD) {
  // A unit cube translated by d sweeps a 1 × 1 × (1 + d) box: volume ratio 1 + d.
  const SweepGenerator cube(hull_points(kUnitCube));
  for (double d : {0.05, 0.3, 1.7}) {
    const auto poses = straight_line({d, 0, 0}, 40);
    EXPECT_NEAR(swept_volume(cube, poses), 1 + d, 1e-9) << "d = " << d;
    EXPECT_NEAR(pose_shift(poses), d, 1e-12);
    EXPECT_NEAR(path_length(poses), d, 1e-12);
  }
}

TEST(Costs, VerticalMotionCountsDoubleWithThePapersWeights) {
  // Weight 2 on z turns a drop of d into one of 2d: 1 + 2d. Unweighted it stays 1 + d.
  const SweepGenerator cube(hull_points(kUnitCube));
  const double d = 0.25;
  const auto poses = straight_line({0, 0, -d}, 40);
  EXPECT_NEAR(swept_volume(cube, poses, &kPaperPoseWeights), 1 + 2 * d, 1e-9);
  EXPECT_NEAR(swept_volume(cube, poses), 1 + d, 1e-9);
  // Along x the paper's weights are 1, so c_w = c_v.
  EXPECT_NEAR(swept_volume(cube, straight_line({d, 0, 0}, 40), &kPaperPoseWeights), 1 + d, 1e-9);
}

TEST(Costs, StillObjectCostsOneZeroZero) {
  const SweepGenerator cube(hull_points(kUnitCube));
  Pose p;
  p.position = {0.3, -0.2, 0.5};
  p.orientation = quaternion_from_rpy({0.1, 0.2, 0.3});
  const std::vector<Pose> still(100, p);
  EXPECT_EQ(swept_volume(cube, still), 1.0);
  EXPECT_EQ(swept_volume(cube, still, &kPaperPoseWeights), 1.0);
  EXPECT_EQ(pose_shift(still), 0.0);
  EXPECT_EQ(path_length(still), 0.0);
}

TEST(Costs, ClosedSquarePathHasLengthFourAAndNoShift) {
  const double a = 0.2;
  std::vector<Pose> poses(5);
  poses[1].position = {a, 0, 0};
  poses[2].position = {a, a, 0};
  poses[3].position = {0, a, 0};  // poses[0] and poses[4] at the origin
  EXPECT_NEAR(path_length(poses), 4 * a, 1e-12);
  EXPECT_NEAR(pose_shift(poses), 0.0, 1e-12);
}

TEST(Costs, BoxSeenAtZeroAndNinetyDegreesSweepsAnOctagon) {
  // A 2 × 1 × 1 box at 0° and at 90° about z: the hull's cross-section is the octagon with
  // corners (±1, ±½) and (±½, ±1): the 2 × 2 square less four corner triangles of area ⅛,
  // 4 − ½ = 3.5. Height 1, over the box's volume 2: 1.75.
  const SweepGenerator box(hull_points(BoxShape{Eigen::Vector3d(2, 1, 1)}));
  std::vector<Pose> poses(2);
  poses[1].orientation = quaternion_from_rpy({0, 0, deg_to_rad(90)});
  EXPECT_NEAR(swept_volume(box, poses), 1.75, 1e-9);
  EXPECT_NEAR(swept_volume_exact(box, poses), 1.75, 1e-9);
}

TEST(Costs, CylinderHullIsWithinOnePercentOfItsVolume) {
  // The rims are 64-gons: area ratio 64/(2π)·sin(2π/64) = 0.99839.
  const CylinderShape can{0.04, 0.12};
  const SweepGenerator generator(hull_points(can));
  const double exact = M_PI * can.radius * can.radius * can.length;
  // Volumes are summed exactly on a 1 nm grid: on a 4 cm can that moves the ratio by ~4e-9.
  EXPECT_NEAR(generator.hull_volume() / exact, 1.0, 0.01);
  EXPECT_NEAR(generator.hull_volume() / exact,
              kCylinderRimPoints / (2 * M_PI) * std::sin(2 * M_PI / kCylinderRimPoints), 1e-8);
}

TEST(Costs, PassiveCostsTakeTheMaximumOverObjects) {
  const SweepGenerator cube(hull_points(kUnitCube));
  const auto near = straight_line({0.1, 0, 0}, 10);
  const auto far = straight_line({0, 0.4, 0}, 10);
  const auto drop = straight_line({0, 0, -0.2}, 10);
  const Costs c = passive_costs({{&cube, &near}, {&cube, &far}, {&cube, &drop}}, kPaperPoseWeights);
  EXPECT_NEAR(c.pose_shift, 0.4, 1e-12);
  EXPECT_NEAR(c.path_length, 0.4, 1e-12);
  EXPECT_NEAR(c.swept_volume, 1.4, 1e-9);
  EXPECT_NEAR(c.weighted_swept_volume, 1.4, 1e-9);  // the drop weighs 1 + 2·0.2 = 1.4 too
  EXPECT_EQ(c.value(CostKind::swept_volume), c.swept_volume);
}

TEST(Costs, NoPassiveObjectsCostNothing) {
  const Costs c = passive_costs({}, kUnweighted);
  for (CostKind k : kAllCostKinds) EXPECT_EQ(c.value(k), 0.0) << to_string(k);
}

// Two unit cubes fed to a CostTracker a sample at a time: the first slides 2 along x (c_v 3 by
// the end, 1 + d), the second stays (c_v 1). Each would cost 2.5 if it fell out.
TEST(CostTracker, WithDropsTheRunningBoundHoldsWhicheverObjectsFallLater) {
  const SweepGenerator cube(hull_points(kUnitCube));
  const auto slide = straight_line({2, 0, 0}, 40);
  const auto run = [&](int samples, bool first_falls) {
    CostTracker tracker({&cube, &cube}, kUnweighted);
    tracker.set_drop_costs({2.5, 2.5});
    for (int i = 0; i <= samples; ++i) tracker.add({slide[static_cast<std::size_t>(i)], Pose{}});
    if (first_falls) tracker.drop(0);
    return tracker;
  };
  // Halfway (c_v 2 so far), before anything fell: the first cube may stay (final c_v 3) or fall
  // (1.5 more, the second's 1 left): the bound is the least of those, max(min(2, 1.5), min(1, 1.5)).
  const double halfway = run(20, false).running(CostKind::swept_volume);
  EXPECT_NEAR(halfway, 1.5, 1e-9);
  const double stays = run(40, false).costs().swept_volume;           // nothing fell: 3
  const double falls = run(40, true).costs().swept_volume + 2.5 - 1;  // less one per fall
  EXPECT_NEAR(stays, 3, 1e-9);
  EXPECT_NEAR(falls, 2.5, 1e-9);
  EXPECT_LE(halfway, std::min(stays, falls));
  // Once it fell, its drop cost less one counts, and it is out of the passive costs.
  EXPECT_NEAR(run(40, true).running(CostKind::swept_volume), 2.5, 1e-9);
  EXPECT_NEAR(run(40, true).costs().swept_volume, 1, 1e-9);
  // Without drops nothing can fall: the running value is the cost so far.
  CostTracker plain({&cube, &cube}, kUnweighted);
  for (int i = 0; i <= 20; ++i) plain.add({slide[static_cast<std::size_t>(i)], Pose{}});
  EXPECT_NEAR(plain.running(CostKind::swept_volume), 2, 1e-9);
}

TEST(Costs, CostKindNamesRoundTrip) {
  for (CostKind k : kAllCostKinds) EXPECT_EQ(parse_cost_kind(to_string(k)), k);
  EXPECT_FALSE(parse_cost_kind("volume"));
}

}  // namespace
}  // namespace sda
