// Tests worker/simbody/point_contact.h: where the points lie, that an object placed touching
// is held where it is, and that a perception with an object inside another settles gently
// (its textbook aims are Engines/Mechanics.*, in physics_validation_test.cc).
#include "worker/simbody/point_contact.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/scene/scene_loader.h"
#include "common/search/perceived_configuration.h"
#include "worker/engines/engines.h"

namespace sda {
namespace {

TEST(PointContact, BoxEdgePointsHaveEachCornerOnceAndNoGapWiderThanTheSpacing) {
  const SimTK::Vec3 half(0.2, 0.15, 0.05);
  const auto points = box_edge_points(half, 0.025);
  // Edges of 0.4, 0.3 and 0.1 m in 16, 12 and 4 segments: 4 × (15 + 11 + 3) inner points and 8 corners.
  EXPECT_EQ(points.size(), 4u * (15 + 11 + 3) + 8);
  int corners = 0;
  for (const auto& p : points) {
    int on_faces = 0;
    for (int axis = 0; axis < 3; ++axis) on_faces += std::abs(std::abs(p[axis]) - half[axis]) < 1e-12;
    EXPECT_GE(on_faces, 2) << "every point is on an edge";
    corners += on_faces == 3;
  }
  EXPECT_EQ(corners, 8);
}

TEST(PointContact, CanPointsLieOnBothRimsAndTheSide) {
  const auto points = can_points(0.04, 0.06, 24, 0.025);
  // 24 lines of 0.12 m in 5 segments: 6 points each, the first and last on the rims.
  ASSERT_EQ(points.size(), 24u * 6);
  for (const auto& p : points) EXPECT_NEAR(std::hypot(p[0], p[1]), 0.04, 1e-12);
  EXPECT_EQ(std::count_if(points.begin(), points.end(), [](const SimTK::Vec3& p) { return p[2] == -0.06; }), 24);
  EXPECT_EQ(std::count_if(points.begin(), points.end(), [](const SimTK::Vec3& p) { return p[2] == 0.06; }), 24);
}

TEST(PointContact, ABoxPlacedOnTheFloorIsHeldWhereItIs) {
  // Each of the n points around its largest face carries m g / n at one rest depth of squeeze,
  // and the springs start one rest depth out: touching is equilibrium, so it neither sinks nor
  // bounces (within a micrometre over 1 s).
  const Scene scene = parse_scene(R"(name: rest
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
workspace: {min: [-1, -1, -1], max: [1, 1, 1]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: box, box: {size: [0.4, 0.3, 0.1]}, mass: 3, pose: {xyz: [0, 0, 0.05]}}
)",
                                  "rest.yaml", ".");
  const auto world = make_engine(EngineKind::simbody)
                         ->world(scene, perceived_configuration(scene), {}, nullptr, -1);  // point contact by default
  world->step_to(1.0);
  EXPECT_NEAR(world->object_poses()[0].position.z(), 0.05, 1e-6);
}

TEST(PointContact, APerceptionWithABoxSunkIntoAnotherIsPushedOutOntoIt) {
  // Perceived 5 mm inside the box below (a scene file may not say so, a perception may), the top
  // box's bottom edge points lie inside the lower box's top face: each pushes up along that
  // face's normal, the nearest, until the box rests on it, its centre at 0.2 + 0.1 m, as placed
  // touching would. The overlap is left to the contact: not pushed apart by geometry first.
  // (Whether a real noisy perception is thrown apart instead, and so the settle's over-damping,
  // is tested on the paper's scene 1 by sda_experiment.)
  const Scene scene = parse_scene(R"(name: sunk
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
workspace: {min: [-1, -1, -1], max: [1, 1, 2]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: bottom, box: {size: [0.4, 0.3, 0.2]}, mass: 4, pose: {xyz: [0, 0, 0.1]}}
  - {name: top, box: {size: [0.3, 0.2, 0.2]}, mass: 2, pose: {xyz: [0, 0, 0.3]}}
)",
                                  "sunk.yaml", ".");
  Configuration perceived = perceived_configuration(scene);
  perceived.poses[1].position.z() -= 0.005;
  SimulationSettings to_the_contact;
  to_the_contact.settle_kept_overlap = -1;
  const Outcome settled = make_simulator(EngineKind::simbody, scene, to_the_contact)->settle(perceived);
  ASSERT_EQ(settled.status, OutcomeStatus::ok) << settled.message;
  EXPECT_NEAR(settled.child.poses[1].position.z(), 0.3, 1e-4);
}

TEST(PointContact, TwoEdgesCrossingBetweenTheirPointsHoldEachOther) {
  // A bar turned 45° about x rests its lowest edge (along x) across a fixed ridge (a box turned
  // 45° about y, its top edge along y), the two edges crossing at their midpoints. Each edge
  // is 0.3125 m long, 13 segments between its points, so the crossing lies 12 mm from the
  // nearest point of either, and each surface falls away at 45° from its edge: no point meets
  // the other body until the bar has sunk 12 mm, which free fall covers in 0.05 s. The edges'
  // own spring carries the bar at the crossing, its whole weight on one spring sized to carry a
  // share of it: the 34 points around its largest face (2 × 14 along x, 2 × 3 between them)
  // each carry m g / 34 at the rest depth, so one carries m g at 34 rest depths, 0.34 mm down.
  // Balanced over the crossing, it has no torque to tip it in 0.1 s.
  const Scene scene = parse_scene(R"(name: crossing
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
  - {name: ridge, box: {size: [0.2, 0.3125, 0.2]}, pose: {xyz: [0, 0, 0.3], rpy_deg: [0, 45, 0]}}
workspace: {min: [-1, -1, -0.1], max: [1, 1, 1.5]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: bar, box: {size: [0.3125, 0.1, 0.1]}, mass: 1, pose: {xyz: [0, 0, 0.512132], rpy_deg: [45, 0, 0]}}
)",
                                  "crossing.yaml", ".");
  const auto world = make_engine(EngineKind::simbody)->world(scene, perceived_configuration(scene), {}, nullptr, -1);
  world->step_to(0.1);
  EXPECT_NEAR(world->object_poses()[0].position.z(), 0.512132 - 34 * 1e-5, 5e-5);
}

}  // namespace
}  // namespace sda
