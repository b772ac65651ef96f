// Tests common/geometry/convex_overlap.h: penetration depths of boxes and triangles worked out by hand.
#include "common/geometry/convex_overlap.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/geometry/pose.h"
#include "common/scene/shape.h"

namespace sda {
namespace {

ConvexPolytope cube_at(const Eigen::Vector3d& centre, double yaw_deg = 0, double side = 1) {
  Pose p;
  p.position = centre;
  p.orientation = quaternion_from_rpy({0, 0, deg_to_rad(yaw_deg)});
  std::vector<Eigen::Vector3d> pts;
  for (const auto& v : hull_points(BoxShape{Eigen::Vector3d::Constant(side)})) pts.push_back(p * v);
  return convex_polytope(pts);
}

TEST(ConvexOverlap, SeparatedCubesDoNotOverlap) {
  EXPECT_LT(penetration_depth(cube_at({0, 0, 0}), cube_at({1.1, 0, 0})), 0);
}

TEST(ConvexOverlap, TouchingCubesOverlapByZero) {
  EXPECT_NEAR(penetration_depth(cube_at({0, 0, 0}), cube_at({1.0, 0, 0})), 0.0, 1e-12);
}

TEST(ConvexOverlap, CubesOverlappingAlongXByAQuarter) {
  // Centres 0.75 apart, half-sides 0.5 each: 0.5 + 0.5 − 0.75 = 0.25.
  EXPECT_NEAR(penetration_depth(cube_at({0, 0, 0}), cube_at({0.75, 0.1, -0.05})), 0.25, 1e-12);
}

TEST(ConvexOverlap, ThePenetrationsAxisIsTheWayTheSecondLeaves) {
  // The same quarter along x: b, on a's +x side, leaves along +x; on its −x side, along −x.
  const Penetration right = penetration(cube_at({0, 0, 0}), cube_at({0.75, 0.1, -0.05}));
  EXPECT_NEAR(right.depth, 0.25, 1e-12);
  EXPECT_NEAR((right.axis - Eigen::Vector3d::UnitX()).norm(), 0, 1e-12);
  const Penetration left = penetration(cube_at({0, 0, 0}), cube_at({-0.75, 0.1, -0.05}));
  EXPECT_NEAR((left.axis + Eigen::Vector3d::UnitX()).norm(), 0, 1e-12);
  // Moved by depth·axis, b touches a.
  EXPECT_NEAR(
      penetration_depth(cube_at({0, 0, 0}), cube_at(Eigen::Vector3d(0.75, 0.1, -0.05) + right.depth * right.axis)), 0,
      1e-12);
}

TEST(ConvexOverlap, RotatedCubesCornerDepth) {
  // A cube turned 45° about z reaches √2/2 from its centre along x. Centred at 0.5 + √2/2 − 0.05,
  // its corner edge enters the other cube's +x face by 0.05.
  const double x = 0.5 + std::sqrt(0.5) - 0.05;
  EXPECT_NEAR(penetration_depth(cube_at({0, 0, 0}), cube_at({x, 0, 0}, 45)), 0.05, 1e-9);
}

TEST(ConvexOverlap, SeparationIsTheWidestGapNotTheFirstOneFound) {
  // Unit cubes 1.1 apart along x and 1.3 along y: faces 0.1 apart across x, 0.3 across y, so the
  // widest separating gap is 0.3 (the true distance, between edges, is √(0.1² + 0.3²) ≥ 0.3).
  // penetration_depth only says they are apart: it stops at the first separating axis.
  const ConvexPolytope a = cube_at({0, 0, 0}), b = cube_at({1.1, 1.3, 0});
  EXPECT_NEAR(separation(a, b), 0.3, 1e-12);
  EXPECT_LT(penetration_depth(a, b), 0);
  // Overlapping by a quarter: minus the penetration depth.
  EXPECT_NEAR(separation(cube_at({0, 0, 0}), cube_at({0.75, 0.1, -0.05})), -0.25, 1e-12);
}

TEST(ConvexOverlap, APlacedPolytopeIsTheHullOfThePlacedPoints) {
  Pose pose;
  pose.position = {0.3, -1.2, 2.0};
  pose.orientation = quaternion_from_rpy({0.2, -0.4, 1.1});
  const ConvexPolytope moved = placed(cube_at({0, 0, 0}, 0, 0.5), pose);
  std::vector<Eigen::Vector3d> pts;
  for (const auto& v : hull_points(BoxShape{Eigen::Vector3d::Constant(0.5)})) pts.push_back(pose * v);
  const ConvexPolytope rebuilt = convex_polytope(pts);
  EXPECT_TRUE(moved.bounds.min().isApprox(rebuilt.bounds.min(), 1e-12));
  EXPECT_TRUE(moved.bounds.max().isApprox(rebuilt.bounds.max(), 1e-12));
  // The same overlap with a third body, by every axis both carry.
  const ConvexPolytope other = cube_at({0.6, -1.0, 2.1}, 30);
  EXPECT_NEAR(penetration_depth(moved, other), penetration_depth(rebuilt, other), 1e-12);
  EXPECT_NEAR(separation(moved, other), separation(rebuilt, other), 1e-12);
}

TEST(ConvexOverlap, TriangleThroughABox) {
  // A horizontal triangle 0.1 below a unit cube's top face, spanning it: pushing the cube up by
  // 0.1 (or the triangle down by 0.9) separates them; 0.1 is the shorter.
  const ConvexPolytope cube = cube_at({0, 0, 0});
  const ConvexPolytope tri = triangle_polytope({-3, -3, 0.4}, {3, -3, 0.4}, {0, 3, 0.4});
  EXPECT_NEAR(penetration_depth(cube, tri), 0.1, 1e-12);
  EXPECT_LT(penetration_depth(cube, triangle_polytope({-3, -3, 0.6}, {3, -3, 0.6}, {0, 3, 0.6})), 0);
}

TEST(ConvexOverlap, TriangleBesideABoxDoesNotOverlap) {
  // In the plane z = 0 but entirely at x > 0.6: the in-plane edge normal separates them.
  EXPECT_LT(penetration_depth(cube_at({0, 0, 0}), triangle_polytope({0.6, 0, 0}, {2, -1, 0}, {2, 1, 0})), 0);
}

// A hull of many faces against a box: the axes are pruned by a few extreme vertices, so the
// answer must still be the mechanics one. A ball of radius 0.1 (latitude-longitude points, its
// poles and equator on the axes) whose +x pole enters a box's −x face by 0.02: the shortest way
// out is 0.02 along x, in either order of the arguments.
TEST(ConvexOverlap, AHullOfManyFacesAgainstABoxItEntersGivesTheMechanicsDepth) {
  std::vector<Eigen::Vector3d> ball;
  const int rings = 60, segments = 120;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double theta = M_PI * i / rings, phi = 2 * M_PI * j / segments;
      ball.push_back(
          0.1 * Eigen::Vector3d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)));
    }
  const ConvexPolytope sphere = convex_polytope(ball);
  ASSERT_GT(sphere.face_normals.size(), 1000u);
  const ConvexPolytope box = cube_at({0.08 + 0.1, 0, 0}, 0, 0.2);  // spans x ∈ [0.08, 0.28]
  EXPECT_NEAR(penetration_depth(sphere, box), 0.02, 1e-12);
  EXPECT_NEAR(penetration_depth(box, sphere), 0.02, 1e-12);
  EXPECT_NEAR(separation(sphere, box), -0.02, 1e-12);
  const ConvexPolytope apart = cube_at({0.13 + 0.1, 0, 0}, 0, 0.2);  // 3 cm beyond the pole
  EXPECT_LE(penetration_depth(sphere, apart), 0);
  EXPECT_NEAR(separation(sphere, apart), 0.03, 1e-12);
}

}  // namespace
}  // namespace sda
