#include "worker/simulation/grasp_planner.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "common/geometry/convex_overlap.h"
#include "common/scene/environment_overlap.h"

namespace sda {
namespace {

constexpr double kPathSampleSpacing = 0.01;  // [m] between collision checks along a path

// Half-extents of the shape's bounding box in its own frame.
Eigen::Vector3d half_extents(const Shape& shape) {
  Eigen::AlignedBox3d box;
  for (const auto& p : hull_points(shape)) box.extend(p);
  return box.sizes() / 2;
}

// Builds the candidates for one active object in one configuration.
class CandidateBuilder {
 public:
  CandidateBuilder(const Scene& scene, const Configuration& configuration, int active,
                   const SimulationSettings& settings)
      : scene_(scene), config_(configuration), active_(active), settings_(settings), environment_(scene.environment) {
    for (std::size_t i = 0; i < config_.objects.size(); ++i)
      if (config_.objects[i] == active_) active_pose_ = config_.poses[i];
  }

  GraspPlan candidate(const std::string& name, const Eigen::Vector3d& approach) {
    GraspPlan plan;
    plan.name = name;
    const Eigen::Vector3d& out = scene_.access.direction;
    const Shape& shape = scene_.objects[active_].shape;
    const Eigen::Vector3d half = half_extents(shape);

    // The object face that looks most along the approach.
    const Eigen::Matrix3d r = active_pose_.orientation.toRotationMatrix();
    int axis = 0;
    for (int k = 1; k < 3; ++k)
      if (std::abs(r.col(k).dot(approach)) > std::abs(r.col(axis).dot(approach))) axis = k;
    const Eigen::Vector3d normal = r.col(axis) * (r.col(axis).dot(approach) >= 0 ? 1.0 : -1.0);
    const Eigen::Vector3d face = active_pose_.position + normal * half[axis];

    const BoxShape& paddle = scene_.gripper.box;
    plan.paddle_orientation = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), approach);
    plan.grasp_position = face + approach * paddle.size.x() / 2;

    // Start clear of every object along the approach.
    double clear = 0;
    for (std::size_t i = 0; i < config_.objects.size(); ++i) {
      double reach = -INFINITY;
      for (const auto& p : transformed(hull_points(scene_.objects[config_.objects[i]].shape), config_.poses[i]))
        reach = std::max(reach, (p - plan.grasp_position).dot(approach));
      clear = std::max(clear, reach);
    }
    const Eigen::Vector3d start = plan.grasp_position + approach * (clear + paddle.size.x() / 2 + settings_.standoff);
    const Eigen::Vector3d lifted = plan.grasp_position + Eigen::Vector3d::UnitZ() * settings_.lift;
    const double exit = exit_distance(lifted - plan.grasp_position, out);
    const double slow = std::min(exit, clear_distance(lifted - plan.grasp_position, out));

    plan.path = GripperPath(start);
    const double speed = scene_.gripper.speed, min_time = settings_.min_segment_time;
    plan.grasp_time = plan.path.move_to(plan.grasp_position, speed, min_time);
    plan.path.move_to(lifted, speed, min_time);
    plan.release_time = plan.path.move_to(lifted + out * slow, speed, min_time);
    if (exit > slow) plan.release_time = plan.path.move_to(lifted + out * exit, settings_.free_space_speed, min_time);

    plan.rejection = collision(plan, start);
    plan.feasible = plan.rejection.empty();
    return plan;
  }

 private:
  // The active object moved by `offset` (it is carried without turning).
  Pose active_at(const Eigen::Vector3d& offset) const {
    Pose p = active_pose_;
    p.position += offset;
    return p;
  }
  static Pose paddle_pose(const GraspPlan& plan, const Eigen::Vector3d& at) {
    Pose p;
    p.position = at;
    p.orientation = plan.paddle_orientation;
    return p;
  }

  // How far along `out` the active object, already shifted by `offset`, must travel to be
  // exit_margin beyond the workspace through some face of it.
  double exit_distance(const Eigen::Vector3d& offset, const Eigen::Vector3d& out) const {
    const auto points = transformed(hull_points(scene_.objects[active_].shape), active_at(offset));
    double best = INFINITY;
    for (int k = 0; k < 3; ++k) {
      if (std::abs(out[k]) < 1e-9) continue;
      double need = 0;
      for (const auto& p : points) {
        const double s = out[k] < 0 ? (p[k] - scene_.workspace.min[k] + settings_.exit_margin) / -out[k]
                                    : (scene_.workspace.max[k] - p[k] + settings_.exit_margin) / out[k];
        need = std::max(need, s);
      }
      best = std::min(best, need);
    }
    return best;
  }

  // How far along `out` the active object, shifted by `offset`, must travel until it is
  // clear_margin past every other object whose extent across `out` overlaps its own.
  double clear_distance(const Eigen::Vector3d& offset, const Eigen::Vector3d& out) const {
    Eigen::AlignedBox3d carried;
    for (const auto& p : transformed(hull_points(scene_.objects[active_].shape), active_at(offset))) carried.extend(p);
    const double trailing = carried.min().dot(out.cwiseMax(0)) + carried.max().dot(out.cwiseMin(0));
    double need = 0;
    for (std::size_t i = 0; i < config_.objects.size(); ++i) {
      if (config_.objects[i] == active_) continue;
      Eigen::AlignedBox3d other;
      for (const auto& p : transformed(hull_points(scene_.objects[config_.objects[i]].shape), config_.poses[i]))
        other.extend(p);
      bool in_corridor = true;  // overlapping on every axis the motion does not run along
      for (int k = 0; k < 3; ++k)
        if (std::abs(out[k]) < 0.5 && (other.min()[k] > carried.max()[k] + settings_.clear_margin ||
                                       other.max()[k] < carried.min()[k] - settings_.clear_margin))
          in_corridor = false;
      if (!in_corridor) continue;
      const double leading = other.max().dot(out.cwiseMax(0)) + other.min().dot(out.cwiseMin(0));
      need = std::max(need, leading - trailing + settings_.clear_margin);
    }
    return need;
  }

  std::string collision(const GraspPlan& plan, const Eigen::Vector3d& start) const {
    const auto paddle = hull_points(scene_.gripper.box);
    const auto carried = hull_points(scene_.objects[active_].shape);
    const double end = plan.release_time;
    const double length =
        (plan.grasp_position - start).norm() + settings_.lift + (plan.path.position(end) - plan.grasp_position).norm();
    const int samples = std::max(2, static_cast<int>(length / kPathSampleSpacing));
    for (int i = 0; i <= samples; ++i) {
      // Sample by time; the quintic slows at waypoints, so samples crowd there, never thin out below spacing/2.
      const double t = end * i / samples;
      const Eigen::Vector3d at = plan.path.position(t);
      const bool carrying = t > plan.grasp_time;
      const EnvironmentContact hit = environment_.deepest(convex_polytope(transformed(paddle, paddle_pose(plan, at))));
      if (hit.depth > settings_.path_clearance)
        return "the gripper hits '" + scene_.environment[hit.part].name + "' " +
               (carrying ? "extracting" : "approaching");
      if (carrying) {
        const Eigen::Vector3d offset = at - plan.grasp_position;
        const EnvironmentContact c = environment_.deepest(convex_polytope(transformed(carried, active_at(offset))));
        if (c.depth > settings_.path_clearance)
          return "the carried object hits '" + scene_.environment[c.part].name + "'";
      }
    }
    return "";
  }

  const Scene& scene_;
  const Configuration& config_;
  int active_;
  const SimulationSettings& settings_;
  EnvironmentOverlap environment_;
  Pose active_pose_;
};

}  // namespace

std::vector<GraspPlan> plan_grasps(const Scene& scene, const Configuration& configuration, int active,
                                   const SimulationSettings& settings) {
  CandidateBuilder builder(scene, configuration, active, settings);
  // `approach` points from the object towards where the gripper comes from.
  return {builder.candidate("access", scene.access.direction), builder.candidate("top", Eigen::Vector3d::UnitZ())};
}

}  // namespace sda
