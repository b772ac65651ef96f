// Tests worker/simulation/object_boxes.h, the geometry locality and the piles' certificate
// share: an object's world box at a pose, "within reach" between boxes, and slots.
#include "worker/simulation/object_boxes.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/search/perceived_configuration.h"
#include "tests/worker/simulation/locality_scenes.h"

namespace sda {
namespace {

TEST(ObjectBoxes, ABoxTurnedAboutTheVerticalSpansWhatItsCornersSpan) {
  const Scene scene = two_stacks();  // cartons of 0.4 × 0.3 × 0.3 m
  const int carton = scene.object_index("a_bottom");
  const Pose upright{{1, 2, 0.15}, Eigen::Quaterniond::Identity()};
  const Eigen::AlignedBox3d box = object_box(scene, carton, upright);
  EXPECT_NEAR(box.sizes().x(), 0.4, 1e-12);
  EXPECT_NEAR(box.sizes().y(), 0.3, 1e-12);
  EXPECT_NEAR(box.center().y(), 2, 1e-12);
  // A quarter turn swaps its footprint; an eighth turn spans (0.4 + 0.3) / √2 both ways.
  const Eigen::AlignedBox3d quarter =
      object_box(scene, carton, {upright.position, quaternion_from_rpy({0, 0, M_PI / 2})});
  EXPECT_NEAR(quarter.sizes().x(), 0.3, 1e-9);
  EXPECT_NEAR(quarter.sizes().y(), 0.4, 1e-9);
  const Eigen::AlignedBox3d eighth =
      object_box(scene, carton, {upright.position, quaternion_from_rpy({0, 0, M_PI / 4})});
  EXPECT_NEAR(eighth.sizes().x(), 0.7 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(eighth.sizes().y(), 0.7 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(eighth.sizes().z(), 0.3, 1e-9);
}

TEST(ObjectBoxes, WithinReachIsCloserThanTheMarginAndOverlapIsDistanceZero) {
  const Eigen::AlignedBox3d a(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1));
  const auto shifted = [&](double x) {
    return Eigen::AlignedBox3d(a.min() + Eigen::Vector3d(x, 0, 0), a.max() + Eigen::Vector3d(x, 0, 0));
  };
  EXPECT_TRUE(within(a, shifted(1.01), 0.02));   // 1 cm apart
  EXPECT_FALSE(within(a, shifted(1.03), 0.02));  // 3 cm apart
  EXPECT_TRUE(within(a, shifted(0.5), 1e-9));    // overlapping
}

TEST(ObjectBoxes, EveryObjectOfAConfigurationHasItsBoxInItsSlot) {
  const Scene scene = two_stacks();
  const Configuration c = perceived_configuration(scene);
  const std::vector<Eigen::AlignedBox3d> boxes = object_boxes(scene, c);
  ASSERT_EQ(boxes.size(), c.objects.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) EXPECT_TRUE(boxes[i].contains(c.poses[i].position)) << i;
  const int b_top = scene.object_index("b_top");
  EXPECT_EQ(c.objects[static_cast<std::size_t>(slot_of(c, b_top))], b_top);
  EXPECT_EQ(slot_of(without(c, b_top), b_top), -1);
}

}  // namespace
}  // namespace sda
