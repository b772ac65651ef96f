// Tests common/geometry/pose.h: the roll-pitch-yaw convention and its round trip.
#include "common/geometry/pose.h"

#include <gtest/gtest.h>

namespace sda {
namespace {

TEST(Pose, YawTurnsXTowardsY) {
  const Eigen::Vector3d v = quaternion_from_rpy({0, 0, deg_to_rad(90)}) * Eigen::Vector3d::UnitX();
  EXPECT_TRUE(v.isApprox(Eigen::Vector3d::UnitY(), 1e-12)) << v.transpose();
}

TEST(Pose, RollTurnsYTowardsZ) {
  const Eigen::Vector3d v = quaternion_from_rpy({deg_to_rad(90), 0, 0}) * Eigen::Vector3d::UnitY();
  EXPECT_TRUE(v.isApprox(Eigen::Vector3d::UnitZ(), 1e-12)) << v.transpose();
}

TEST(Pose, RollIsAppliedBeforeYaw) {
  // R = Rz(90°)·Rx(90°): Rx takes y to z, then Rz leaves z alone.
  const Eigen::Vector3d v = quaternion_from_rpy({deg_to_rad(90), 0, deg_to_rad(90)}) * Eigen::Vector3d::UnitY();
  EXPECT_TRUE(v.isApprox(Eigen::Vector3d::UnitZ(), 1e-12)) << v.transpose();
}

TEST(Pose, RpyRoundTrip) {
  const Rpy rpy{0.3, -0.7, 2.5};
  const Rpy back = rpy_from_quaternion(quaternion_from_rpy(rpy));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], rpy[i], 1e-12);
}

TEST(Pose, TransformsPointsRotationFirst) {
  Pose p;
  p.position = {1, 2, 3};
  p.orientation = quaternion_from_rpy({0, 0, deg_to_rad(90)});
  EXPECT_TRUE((p * Eigen::Vector3d(1, 0, 0)).isApprox(Eigen::Vector3d(1, 3, 3), 1e-12));
}

TEST(Pose, RotationAngleBetween) {
  EXPECT_NEAR(rotation_angle_between(Eigen::Quaterniond::Identity(), quaternion_from_rpy({0, deg_to_rad(30), 0})),
              deg_to_rad(30), 1e-12);
}

}  // namespace
}  // namespace sda
