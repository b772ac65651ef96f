// A rigid pose (position + unit quaternion) and its conversions at the edges of the program.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace sda {

// Rotation is a unit quaternion everywhere inside the program; roll-pitch-yaw appears only in
// files and reports. Convention: R = Rz(yaw) · Ry(pitch) · Rx(roll), as in ROS and URDF.
struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               // [m], world frame
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // object → world

  Eigen::Vector3d operator*(const Eigen::Vector3d& local_point) const { return orientation * local_point + position; }
};

// Roll, pitch, yaw [rad].
using Rpy = std::array<double, 3>;

Eigen::Quaterniond quaternion_from_rpy(const Rpy& rpy);
Rpy rpy_from_quaternion(const Eigen::Quaterniond& q);

double deg_to_rad(double degrees);
double rad_to_deg(double radians);

// Every point placed by the pose (object frame → world).
std::vector<Eigen::Vector3d> transformed(const std::vector<Eigen::Vector3d>& points, const Pose& pose);

// The angle of the rotation that takes `a` to `b` [rad], in [0, π].
double rotation_angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

}  // namespace sda
