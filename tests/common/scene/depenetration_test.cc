// Tests common/scene/depenetration.h: perceived overlaps pushed out to what is kept, the shortest
// way, with nothing that does not overlap moved. Expectations are the geometry of boxes.
#include "common/scene/depenetration.h"

#include <gtest/gtest.h>

#include "common/scene/scene_checks.h"

namespace sda {
namespace {

constexpr double kKept = 0.0005;  // [m]

SceneObject box(const std::string& name, const Eigen::Vector3d& at, double size = 0.2) {
  SceneObject o;
  o.name = name;
  o.shape = BoxShape{Eigen::Vector3d::Constant(size)};
  o.mass = 1;
  o.pose.position = at;
  return o;
}

Scene with(std::vector<SceneObject> objects, std::vector<EnvironmentPart> environment) {
  Scene s;
  s.objects = std::move(objects);
  s.environment = std::move(environment);
  s.workspace = {Eigen::Vector3d(-2, -2, -0.5), Eigen::Vector3d(2, 2, 2)};
  return s;
}

EnvironmentPart floor_plane() { return {"floor", PlaneShape{Eigen::Vector3d::UnitZ(), 0}, {}, 0.6}; }

Depenetration run(const Scene& s, int max_rounds = 100) {
  std::vector<int> objects;
  std::vector<Pose> poses;
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    objects.push_back(static_cast<int>(i));
    poses.push_back(s.objects[i].pose);
  }
  return Depenetrator(s)(objects, poses, kKept, max_rounds);
}

// The scene with the poses put back, for the overlap check to measure what is left.
Scene placed_at(Scene s, const std::vector<Pose>& poses) {
  for (std::size_t i = 0; i < poses.size(); ++i) s.objects[i].pose = poses[i];
  return s;
}

// 0.2 m boxes 0.194 m apart share 6 mm along x; all but kept/2 goes, half from each, along x.
TEST(Depenetration, TwoBoxesPartHalfEachAlongTheirShortestWayOut) {
  const Scene s = with({box("a", {0, 0, 0.1}), box("b", {0.194, 0, 0.1})}, {});
  const Depenetration d = run(s);
  EXPECT_NEAR(d.deepest_before, 0.006, 1e-9);
  EXPECT_NEAR(d.poses[0].position.x(), -0.002875, 1e-9);
  EXPECT_NEAR(d.poses[1].position.x(), 0.196875, 1e-9);
  for (const Pose& p : d.poses) {
    EXPECT_NEAR(p.position.y(), 0, 1e-12);
    EXPECT_NEAR(p.position.z(), 0.1, 1e-12);
  }
  EXPECT_NEAR(deepest_overlap(placed_at(s, d.poses)).depth, kKept / 2, 1e-9);
  EXPECT_NEAR(d.deepest_after, kKept / 2, 1e-9);
}

// 4 mm into the floor, 3 mm into a wall at x = 0.5 (normal −x): up 3.75 mm and back 2.75 mm.
TEST(Depenetration, ABoxInACornerLeavesTheFloorAndTheWall) {
  const Scene s = with({box("a", {0.403, 0, 0.096})},
                       {floor_plane(), {"wall", PlaneShape{-Eigen::Vector3d::UnitX(), -0.5}, {}, 0.6}});
  const Depenetration d = run(s);
  EXPECT_NEAR(d.poses[0].position.z(), 0.09975, 1e-9);
  EXPECT_NEAR(d.poses[0].position.x(), 0.40025, 1e-9);
  EXPECT_NEAR(deepest_overlap(placed_at(s, d.poses)).depth, kKept / 2, 1e-9);
}

// A stack of three sunk 3 mm into each other and into the floor: pushing a pair apart pushes
// the lowest back into the floor, so it takes rounds, and every overlap ends at most kept.
TEST(Depenetration, ASunkStackRisesUntilNoOverlapIsDeeperThanKept) {
  const Scene s =
      with({box("low", {0, 0, 0.097}), box("mid", {0, 0, 0.294}), box("top", {0, 0, 0.491})}, {floor_plane()});
  const Depenetration d = run(s);
  EXPECT_GT(d.rounds, 1);
  EXPECT_LT(d.rounds, 100);
  EXPECT_LE(d.deepest_after, kKept + 1e-9);
  EXPECT_LE(deepest_overlap(placed_at(s, d.poses)).depth, kKept + 1e-9);
  // Each stays over the one below; each rose at most by what was overlapping below it.
  for (const Pose& p : d.poses) EXPECT_NEAR(p.position.head<2>().norm(), 0, 1e-12);
  EXPECT_GE(d.poses[2].position.z() - d.poses[1].position.z(), 0.2 - kKept - 1e-9);
  EXPECT_LE(d.poses[2].position.z(), 0.491 + 0.009);
}

// Poses that overlap by less than kept, or touch nothing, are returned to the bit.
TEST(Depenetration, WhatOverlapsByNoMoreThanKeptIsNotMoved) {
  const Scene s =
      with({box("a", {0, 0, 0.0998}), box("b", {0.1997, 0, 0.0998}), box("c", {1, 1, 0.5})}, {floor_plane()});
  const Depenetration d = run(s);
  for (std::size_t i = 0; i < s.objects.size(); ++i)
    EXPECT_EQ(d.poses[i].position, s.objects[i].pose.position) << s.objects[i].name;
  EXPECT_EQ(d.rounds, 0);
}

// A board meshed as two triangles meeting along a diagonal: a box sunk 3 mm into it over that
// diagonal leaves upwards (the faces' outward normal), not sideways off one triangle.
TEST(Depenetration, OutOfAMeshAlongItsFacesOutwardNormal) {
  MeshShape board;
  board.mesh.vertices = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  board.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  const Scene s = with({box("a", {0.01, 0, 0.097})}, {{"board", board, {}, 0.6}});
  const Depenetration d = run(s);
  EXPECT_NEAR(d.poses[0].position.z(), 0.09975, 1e-9);
  EXPECT_NEAR(d.poses[0].position.x(), 0.01, 1e-12);
  EXPECT_NEAR(d.poses[0].position.y(), 0, 1e-12);
}

// Two boxes wedged between walls closer than they are wide cannot part: the rounds stop at the
// cap and say what is left.
TEST(Depenetration, WhatCannotBePushedApartStopsAtTheCap) {
  const Scene s = with({box("a", {0.1, 0, 0.1}), box("b", {0.29, 0, 0.1})},
                       {{"left", PlaneShape{Eigen::Vector3d::UnitX(), 0}, {}, 0.6},
                        {"right", PlaneShape{-Eigen::Vector3d::UnitX(), -0.39}, {}, 0.6}});
  const Depenetration d = run(s, 20);
  EXPECT_EQ(d.rounds, 20);
  EXPECT_GT(d.deepest_after, kKept);
  EXPECT_LT(d.deepest_after, 0.011);
}

}  // namespace
}  // namespace sda
