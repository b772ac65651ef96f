// Tests common/scene/mass_properties.h against the textbook inertias of uniform solids: a box
// m(b² + c²)/12, a cylinder m(3r² + L²)/12 about a diameter and mr²/2 about its axis, and a mesh
// of a cube, whose inertia must be the box's.
#include "common/scene/mass_properties.h"

#include <gtest/gtest.h>

#include "common/scene/scene_loader.h"

namespace sda {
namespace {

TEST(MassProperties, ABoxsInertiaIsTheTextbooks) {
  const Eigen::Matrix3d i = unit_inertia(BoxShape{{0.4, 0.3, 0.2}});
  EXPECT_NEAR(i(0, 0), (0.09 + 0.04) / 12, 1e-15);
  EXPECT_NEAR(i(1, 1), (0.16 + 0.04) / 12, 1e-15);
  EXPECT_NEAR(i(2, 2), (0.16 + 0.09) / 12, 1e-15);
  EXPECT_EQ(i(0, 1), 0);  // principal axes along the body's
}

TEST(MassProperties, ACylindersInertiaIsTheTextbooks) {
  const Eigen::Matrix3d i = unit_inertia(CylinderShape{0.05, 0.12});
  EXPECT_NEAR(i(0, 0), (3 * 0.0025 + 0.0144) / 12, 1e-15);
  EXPECT_NEAR(i(1, 1), i(0, 0), 1e-15);
  EXPECT_NEAR(i(2, 2), 0.0025 / 2, 1e-15);
}

TEST(MassProperties, ACubeMeshHasTheInertiaOfTheCube) {
  // tests/data/unit_cube.obj at scale 0.5: a 0.5 m cube, (0.25 + 0.25)/12 = 1/24 m² per kg about each axis.
  const Scene scene = parse_scene(R"(name: mesh-cube
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
workspace: {min: [-1, -1, -0.1], max: [1, 1, 1]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: cube, mesh: {file: unit_cube.obj, scale: 0.5}, mass: 1, pose: {xyz: [0, 0, 0.25]}}
)",
                                  "inline.yaml", SDA_TEST_DATA_DIR);
  const Eigen::Matrix3d i = unit_inertia(scene.objects[0].shape);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(i(k, k), 1.0 / 24, 1e-12) << k;
  EXPECT_NEAR(i(0, 1), 0, 1e-12);
  EXPECT_NEAR(i(1, 2), 0, 1e-12);
}

}  // namespace
}  // namespace sda
