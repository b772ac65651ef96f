// Tests worker/simbody/point_contact.h: where the points lie, that an object placed touching
// is held where it is, and that Simbody with point contact meets every textbook aim of
// docs/physics-validation.md (the same cases, through worker/engines/physics_validation.h).
#include "worker/simbody/point_contact.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/scene/scene_loader.h"
#include "common/search/perceived_configuration.h"
#include "worker/engines/engines.h"
#include "worker/engines/physics_validation.h"

namespace sda {
namespace {

constexpr double kDeg = M_PI / 180;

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

SimulationSettings point_contact() {
  SimulationSettings s;
  s.point_contact = true;
  return s;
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
  const auto world =
      make_engine(EngineKind::simbody)->world(scene, perceived_configuration(scene), point_contact(), nullptr, -1);
  world->step_to(1.0);
  EXPECT_NEAR(world->object_poses()[0].position.z(), 0.05, 1e-6);
}

// The textbook cases, worked out in tests/worker/engines/physics_validation_test.cc, held to the
// aims MuJoCo meets: tipping ±2°, sliding ±1.5°, toppling overhang ±0.02, no slip over 1 mm.
TEST(PointContact, SimbodyWithPointContactMeetsEveryTextbookAim) {
  const SimulationSettings s = point_contact();
  EXPECT_NEAR(sliding_onset(EngineKind::simbody, s) / kDeg, std::atan(0.6) / kDeg, 1.5);
  EXPECT_NEAR(box_tipping_angle(EngineKind::simbody, s) / kDeg, std::atan(1.0 / 3) / kDeg, 2.0);
  EXPECT_NEAR(can_tipping_angle(EngineKind::simbody, s) / kDeg, std::atan(0.08 / 0.12) / kDeg, 2.0);
  EXPECT_NEAR(overhang_at_toppling(EngineKind::simbody, s), 0.5, 0.02);
  EXPECT_NEAR(landing_time(EngineKind::simbody, s), std::sqrt(2 * 0.5 / 9.81), 0.005);
  const StackSlip slip = stack_slip_on_incline(EngineKind::simbody, s);
  EXPECT_LT(slip.middle_on_bottom, 1e-3);
  EXPECT_LT(slip.top_on_middle, 1e-3);
  EXPECT_LT(slip.bottom, 1e-3);
}

}  // namespace
}  // namespace sda
