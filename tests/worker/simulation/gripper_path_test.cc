// Tests worker/simulation/gripper_path.h: quintic segments start and end at rest and peak at the speed.
#include "worker/simulation/gripper_path.h"

#include <gtest/gtest.h>

namespace sda {
namespace {

TEST(GripperPath, QuinticSegmentsRestAtWaypointsAndPeakAtTheSpeed) {
  GripperPath path(Eigen::Vector3d::Zero());
  // 0.5 m at 0.25 m/s: T = 1.875 · 0.5 / 0.25 = 3.75 s, peak speed 0.25 m/s at T/2.
  const double t1 = path.move_to({0.5, 0, 0}, 0.25, 0.1);
  EXPECT_NEAR(t1, 3.75, 1e-12);
  const double t2 = path.move_to({0.5, 0, 0.03}, 0.25, 0.3);
  EXPECT_NEAR(t2 - t1, 0.3, 1e-12);  // 0.225 s from the speed, raised to the minimum
  EXPECT_TRUE(path.position(0).isZero());
  EXPECT_TRUE(path.position(t1).isApprox(Eigen::Vector3d(0.5, 0, 0)));
  EXPECT_NEAR(path.velocity(t1 / 2).x(), 0.25, 1e-12);
  EXPECT_NEAR(path.position(t1 / 2).x(), 0.25, 1e-12);  // symmetric: half way at half time
  EXPECT_NEAR(path.velocity(t1 - 1e-9).norm(), 0, 1e-6);
  EXPECT_NEAR(path.acceleration(t1 / 2).norm(), 0, 1e-12);  // the speed peaks there
  EXPECT_TRUE(path.position(t2 + 5).isApprox(Eigen::Vector3d(0.5, 0, 0.03)));
}

TEST(GripperPath, VelocityIsTheDerivativeOfPosition) {
  GripperPath path(Eigen::Vector3d(1, 2, 3));
  path.move_to({1.4, 2.1, 3}, 0.3, 0.1);
  for (double t : {0.3, 0.9, 1.7}) {
    const double h = 1e-6;
    const Eigen::Vector3d numeric = (path.position(t + h) - path.position(t - h)) / (2 * h);
    EXPECT_TRUE(numeric.isApprox(path.velocity(t), 1e-6)) << t;
    const Eigen::Vector3d accel = (path.velocity(t + h) - path.velocity(t - h)) / (2 * h);
    EXPECT_TRUE(accel.isApprox(path.acceleration(t), 1e-5)) << t;
  }
}

}  // namespace
}  // namespace sda
