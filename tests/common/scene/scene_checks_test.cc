// Tests common/scene/scene_checks.h's deepest_overlap (the checks that refuse a scene are tested
// through loading it: tests/common/scene/scene_loader_test.cc).
#include "common/scene/scene_checks.h"

#include <gtest/gtest.h>

namespace sda {
namespace {

SceneObject box(const std::string& name, double x, double z) {
  SceneObject o;
  o.name = name;
  o.shape = BoxShape{Eigen::Vector3d(0.2, 0.2, 0.2)};
  o.mass = 1;
  o.pose.position = {x, 0, z};
  return o;
}

Scene on_a_floor() {
  Scene s;
  s.environment.push_back({"floor", PlaneShape{}, {}, 0.6});
  s.workspace = {Eigen::Vector3d(-1, -1, -0.1), Eigen::Vector3d(1, 1, 1)};
  return s;
}

TEST(DeepestOverlap, NothingTouchingIsNoOverlap) {
  Scene s = on_a_floor();
  s.objects = {box("a", 0, 0.2), box("b", 0.5, 0.2)};  // both 0.1 m above the floor
  EXPECT_EQ(deepest_overlap(s).depth, 0);
  EXPECT_TRUE(deepest_overlap(s).object.empty());
}

// Two 0.2 m boxes 0.195 m apart share 5 mm along x; the first sits 1 mm into the floor.
TEST(DeepestOverlap, TheDeepestPairIsNamedWithItsDepth) {
  Scene s = on_a_floor();
  s.objects = {box("a", 0, 0.099), box("b", 0.195, 0.15)};
  const DeepestOverlap d = deepest_overlap(s);
  EXPECT_NEAR(d.depth, 0.005, 1e-9);
  EXPECT_EQ(d.object, "a");
  EXPECT_EQ(d.other, "object 'b'");
  s.objects[1].pose.position.x() = 0.5;  // apart: the floor's 1 mm is the deepest
  const DeepestOverlap floor = deepest_overlap(s);
  EXPECT_NEAR(floor.depth, 0.001, 1e-9);
  EXPECT_EQ(floor.other, "environment part 'floor'");
}

}  // namespace
}  // namespace sda
