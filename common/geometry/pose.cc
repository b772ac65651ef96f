#include "common/geometry/pose.h"

#include <algorithm>
#include <cmath>

namespace sda {

Eigen::Quaterniond quaternion_from_rpy(const Rpy& rpy) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()));
}

Rpy rpy_from_quaternion(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

double deg_to_rad(double degrees) { return degrees * M_PI / 180.0; }
double rad_to_deg(double radians) { return radians * 180.0 / M_PI; }

std::vector<Eigen::Vector3d> transformed(const std::vector<Eigen::Vector3d>& points, const Pose& pose) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(pose * p);
  return out;
}

double rotation_angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) { return a.angularDistance(b); }

}  // namespace sda
