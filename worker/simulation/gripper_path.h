// A gripper trajectory: straight segments between waypoints, each a quintic (minimum-jerk)
// rest-to-rest motion, so velocity and acceleration are continuous and zero at every waypoint.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace sda {

class GripperPath {
 public:
  // Starts at `start` at time 0.
  explicit GripperPath(const Eigen::Vector3d& start) : start_(start) {}

  // Appends a segment to `to` taking as long as a quintic needs to peak at `speed`
  // (1.875 · distance / speed), at least `min_time`. Returns the segment's end time.
  double move_to(const Eigen::Vector3d& to, double speed, double min_time);

  Eigen::Vector3d position(double t) const;
  Eigen::Vector3d velocity(double t) const;
  Eigen::Vector3d acceleration(double t) const;
  double duration() const { return segments_.empty() ? 0 : segments_.back().end; }
  // Every waypoint and segment time, in order: equal for equal paths, to the bit.
  std::vector<double> fingerprint() const;

 private:
  struct Segment {
    Eigen::Vector3d from, to;
    double begin, end;
  };
  // The segment containing t (the first before 0, the last after the end) and τ ∈ [0, 1].
  const Segment* at(double t, double& tau) const;

  Eigen::Vector3d start_;
  std::vector<Segment> segments_;
};

}  // namespace sda
