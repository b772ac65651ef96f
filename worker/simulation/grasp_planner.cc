#include "worker/simulation/grasp_planner.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "common/geometry/convex_overlap.h"
#include "common/scene/environment_overlap.h"

namespace sda {
namespace {

constexpr double kPathSampleSpacing = 0.01;  // [m] between collision checks along a path
constexpr int kApproachSamples = 8;          // clearance checks along an approach
constexpr double kMinShift = 0.002;          // [m] a shorter shift is no other candidate
constexpr double kEnoughClearance = 1.0;     // [m] clearances are capped here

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
    for (std::size_t i = 0; i < config_.objects.size(); ++i) {
      if (config_.objects[i] == active_) active_pose_ = config_.poses[i];
      hulls_.push_back(
          convex_polytope(transformed(hull_points(scene_.objects[config_.objects[i]].shape), config_.poses[i])));
    }
    active_points_ = hull_points(scene_.objects[active_].shape);
    active_hull_ = convex_polytope(active_points_);
    paddle_hull_ = convex_polytope(hull_points(scene_.gripper.box));
  }

  // One candidate: the paddle comes in along `approach`, rolled `roll` about it, onto the face
  // that looks most that way, at `shift` (in the face's axes u, v, as multiples of the offset
  // that face allows: −1, 0 or 1). Empty when that shift is the same as no shift.
  std::optional<GraspPlan> candidate(const std::string& name, const Eigen::Vector3d& approach, bool roll, int shift_u,
                                     int shift_v) {
    GraspPlan plan;
    plan.name = name;
    const Eigen::Vector3d& out = scene_.access.direction;
    const Shape& shape = scene_.objects[active_].shape;
    const Eigen::Vector3d half = half_extents(shape);
    const BoxShape& paddle = scene_.gripper.box;
    plan.paddle_orientation = paddle_orientation(approach, roll);

    // The object face that looks most along the approach, and its two axes in the face.
    const Eigen::Matrix3d r = active_pose_.orientation.toRotationMatrix();
    int axis = 0;
    for (int k = 1; k < 3; ++k)
      if (std::abs(r.col(k).dot(approach)) > std::abs(r.col(axis).dot(approach))) axis = k;
    const Eigen::Vector3d normal = r.col(axis) * (r.col(axis).dot(approach) >= 0 ? 1.0 : -1.0);
    Eigen::Vector3d face = active_pose_.position + normal * half[axis];
    const Eigen::Matrix3d p = plan.paddle_orientation.toRotationMatrix();
    const Eigen::Vector3d paddle_half = paddle.size / 2;
    std::string where;
    for (auto [along, shift] : {std::pair{(axis + 1) % 3, shift_u}, std::pair{(axis + 2) % 3, shift_v}}) {
      if (shift == 0) continue;
      const double step = face_shift(r.col(along), half[along], p, paddle_half);
      if (step < kMinShift) return std::nullopt;
      const Eigen::Vector3d offset = r.col(along) * step * shift;
      face += offset;
      where += describe_shift(offset);
    }
    if (roll) plan.name += " rolled 90°";
    if (!where.empty()) plan.name += " shifted" + where;
    plan.grasp_position = face + approach * paddle.size.x() / 2;

    // Start clear of every object along the approach.
    double clear = 0;
    for (const auto& hull : hulls_) clear = std::max(clear, reach(hull, plan.grasp_position, approach));
    const Eigen::Vector3d start = plan.grasp_position + approach * (clear + paddle.size.x() / 2 + settings_.standoff);
    const Eigen::Vector3d lifted = plan.grasp_position + Eigen::Vector3d::UnitZ() * settings_.lift;
    const double exit = exit_distance(lifted - plan.grasp_position, out);
    const double slow = std::min(exit, clear_distance(lifted - plan.grasp_position, out));

    plan.path = GripperPath(start);
    const double speed = scene_.gripper.speed, min_time = settings_.min_segment_time;
    // Through free space fast, as the way out does: until clear_margin from the nearest object
    // the paddle could meet on its way in; from there at the gripper's speed.
    const double near =
        near_distance(plan, approach) + paddle.size.x() / 2 + settings_.standoff + settings_.clear_margin;
    if (near < clear + paddle.size.x() / 2 + settings_.standoff)
      plan.path.move_to(plan.grasp_position + approach * near, settings_.free_space_speed, min_time);
    plan.grasp_time = plan.path.move_to(plan.grasp_position, speed, min_time);
    plan.path.move_to(lifted, speed, min_time);
    plan.release_time = plan.path.move_to(lifted + out * slow, speed, min_time);
    if (exit > slow) plan.release_time = plan.path.move_to(lifted + out * exit, settings_.free_space_speed, min_time);
    return plan;
  }

  // Fills in feasible and rejection: the whole path against the static environment.
  void check(GraspPlan& plan) const {
    plan.rejection = collision(plan, plan.path.position(0));
    plan.feasible = plan.rejection.empty();
  }

  // The least distance (lower bound, by separating axes) from the paddle to the environment and
  // to every other object, from the start of the approach to the grasp; negative when it would
  // go into one. The carried object's way out is not counted: the simulation shows what it does.
  double approach_clearance(const GraspPlan& plan) const {
    double least = kEnoughClearance;
    for (int i = 0; i <= kApproachSamples; ++i) {
      const double t = plan.grasp_time * i / kApproachSamples;
      const ConvexPolytope at = placed(paddle_hull_, paddle_pose(plan, plan.path.position(t)));
      least = std::min(least, environment_.clearance(at));
      for (std::size_t o = 0; o < hulls_.size(); ++o) {
        if (config_.objects[o] == active_) continue;
        // Boxes apart are at least their bounds' gap apart: the full test only where that is close.
        if (bounds_gap(hulls_[o].bounds, at.bounds) < least) least = std::min(least, separation(at, hulls_[o]));
      }
    }
    return least;
  }

 private:
  // The paddle's x along the approach. Not rolled: its height (z) as near the vertical as the
  // approach allows, or, coming from above, along the access direction. Rolled: turned 90° about
  // the approach, so its width and height change places.
  Eigen::Quaterniond paddle_orientation(const Eigen::Vector3d& approach, bool roll) const {
    Eigen::Vector3d up = Eigen::Vector3d::UnitZ() - approach * approach.z();
    if (up.norm() < 1e-6) up = scene_.access.direction - approach * approach.dot(scene_.access.direction);
    if (up.norm() < 1e-6) up = approach.unitOrthogonal();
    up.normalize();
    Eigen::Matrix3d frame;
    frame.col(0) = approach;
    frame.col(2) = up;
    frame.col(1) = up.cross(approach);
    Eigen::Quaterniond q(frame);
    if (roll) q = q * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX());
    return q.normalized();
  }

  // How far to shift the grasp point along the face axis `u` (half-extent `face_half`): a paddle
  // wider than the face along u goes past its edge, so it is moved until that edge is
  // shift_clearance inside the face's other edge (its edge then clears, by that much, what lies
  // beside the face: the board under a lying can, a neighbour against it); a narrower paddle is
  // moved until flush with one edge. Never past the face.
  double face_shift(const Eigen::Vector3d& u, double face_half, const Eigen::Matrix3d& paddle,
                    const Eigen::Vector3d& paddle_half) const {
    double along = 0;  // the paddle's half-extent along u
    for (int k = 0; k < 3; ++k) along += std::abs(paddle.col(k).dot(u)) * paddle_half[k];
    const double shift = along > face_half ? along - face_half + settings_.shift_clearance : face_half - along;
    return std::min(shift, face_half);
  }

  // " up 2.7 cm", " -y 1.5 cm": the shift's largest world component.
  static std::string describe_shift(const Eigen::Vector3d& offset) {
    int k = 0;
    for (int i = 1; i < 3; ++i)
      if (std::abs(offset[i]) > std::abs(offset[k])) k = i;
    static const char* const names[3][2] = {{"-x", "+x"}, {"-y", "+y"}, {"down", "up"}};
    char text[48];
    std::snprintf(text, sizeof text, " %s %.1f cm", names[k][offset[k] > 0], std::abs(offset[k]) * 100);
    return text;
  }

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
    const auto points = transformed(active_points_, active_at(offset));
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

  // How far `hull` reaches beyond `from` along `direction`.
  static double reach(const ConvexPolytope& hull, const Eigen::Vector3d& from, const Eigen::Vector3d& direction) {
    double furthest = -INFINITY;
    for (const auto& v : hull.vertices) furthest = std::max(furthest, (v - from).dot(direction));
    return furthest;
  }

  // Whether `other` lies in the corridor of `moving` along `direction`: within clear_margin of it
  // on every axis the motion does not run along.
  bool in_corridor(const Eigen::AlignedBox3d& moving, const Eigen::AlignedBox3d& other,
                   const Eigen::Vector3d& direction) const {
    for (int k = 0; k < 3; ++k)
      if (std::abs(direction[k]) < 0.5 && (other.min()[k] > moving.max()[k] + settings_.clear_margin ||
                                           other.max()[k] < moving.min()[k] - settings_.clear_margin))
        return false;
    return true;
  }

  // How far out along the approach, from the grasp position, the furthest object the paddle
  // could meet on its way in reaches: the objects whose extent across the approach comes within
  // clear_margin of the paddle's at the grasp (0 when none does).
  double near_distance(const GraspPlan& plan, const Eigen::Vector3d& approach) const {
    const Eigen::Vector3d along = approach.normalized();
    const Eigen::AlignedBox3d paddle = placed(paddle_hull_, paddle_pose(plan, plan.grasp_position)).bounds;
    double near = 0;
    for (std::size_t i = 0; i < config_.objects.size(); ++i) {
      if (config_.objects[i] == active_) continue;
      if (!in_corridor(paddle, hulls_[i].bounds, along)) continue;
      near = std::max(near, reach(hulls_[i], plan.grasp_position, along));
    }
    return near;
  }

  // How far along `out` the active object, shifted by `offset`, must travel until it is
  // clear_margin past every other object whose extent across `out` overlaps its own.
  double clear_distance(const Eigen::Vector3d& offset, const Eigen::Vector3d& out) const {
    Eigen::AlignedBox3d carried;
    for (const auto& p : transformed(active_points_, active_at(offset))) carried.extend(p);
    const double trailing = carried.min().dot(out.cwiseMax(0)) + carried.max().dot(out.cwiseMin(0));
    double need = 0;
    for (std::size_t i = 0; i < config_.objects.size(); ++i) {
      if (config_.objects[i] == active_) continue;
      const Eigen::AlignedBox3d& other = hulls_[i].bounds;
      if (!in_corridor(carried, other, out)) continue;
      const double leading = other.max().dot(out.cwiseMax(0)) + other.min().dot(out.cwiseMin(0));
      need = std::max(need, leading - trailing + settings_.clear_margin);
    }
    return need;
  }

  std::string collision(const GraspPlan& plan, const Eigen::Vector3d& start) const {
    const double end = plan.release_time;
    const double length =
        (plan.grasp_position - start).norm() + settings_.lift + (plan.path.position(end) - plan.grasp_position).norm();
    const int samples = std::max(2, static_cast<int>(length / kPathSampleSpacing));
    for (int i = 0; i <= samples; ++i) {
      // Sample by time; the quintic slows at waypoints, so samples crowd there, never thin out below spacing/2.
      const double t = end * i / samples;
      const Eigen::Vector3d at = plan.path.position(t);
      const bool carrying = t > plan.grasp_time;
      const EnvironmentContact hit = environment_.deepest(placed(paddle_hull_, paddle_pose(plan, at)));
      if (hit.depth > settings_.path_clearance)
        return "the gripper hits '" + scene_.environment[hit.part].name + "' " +
               (carrying ? "extracting" : "approaching");
      if (carrying) {
        const Eigen::Vector3d offset = at - plan.grasp_position;
        const EnvironmentContact c = environment_.deepest(placed(active_hull_, active_at(offset)));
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
  std::vector<ConvexPolytope> hulls_;           // every object's, in the configuration's order
  std::vector<Eigen::Vector3d> active_points_;  // the active object's hull points, in its frame
  ConvexPolytope active_hull_, paddle_hull_;    // in their own frames
};

}  // namespace

std::vector<GraspPlan> plan_grasps(const Scene& scene, const Configuration& configuration, int active,
                                   const SimulationSettings& settings) {
  CandidateBuilder builder(scene, configuration, active, settings);
  // `approach` points from the object towards where the gripper comes from.
  const Eigen::Vector3d access = scene.access.direction, up = Eigen::Vector3d::UnitZ();
  std::vector<std::pair<std::string, Eigen::Vector3d>> approaches{{"access", access}};
  Eigen::Vector3d side = up.cross(access);
  if (side.norm() > 1e-6) {  // an access from above has no cone of its own: "top" is it
    side.normalize();
    const double c = std::cos(settings.approach_tilt), s = std::sin(settings.approach_tilt);
    const int degrees = static_cast<int>(std::lround(settings.approach_tilt * 180 / M_PI));
    const std::string tilt = " " + std::to_string(degrees) + "°";
    approaches.push_back({"access from above" + tilt, (access * c + up * s).normalized()});
    approaches.push_back({"access from the left" + tilt, (access * c + side * s).normalized()});
    approaches.push_back({"access from the right" + tilt, (access * c - side * s).normalized()});
  }
  approaches.push_back({"top", up});

  std::vector<GraspPlan> candidates;
  for (const auto& [name, approach] : approaches)
    for (bool roll : {false, true})
      for (int u : {0, 1, -1})
        for (int v : {0, 1, -1})
          if (auto plan = builder.candidate(name, approach, roll, u, v)) candidates.push_back(std::move(*plan));
  // Clear enough keeps the order above, the access centre first; closer than that, the clearer
  // first. A paddle that would push into something comes last. Clearance and the environment
  // check along the whole path are the costly parts, so candidates are taken in the order above
  // and the search stops as soon as enough clear ones are feasible: the rest could only follow.
  std::vector<GraspPlan> checked, close;
  int feasible = 0;
  for (GraspPlan& plan : candidates) {
    plan.clearance = builder.approach_clearance(plan);
    if (plan.clearance < settings.grasp_clearance) {
      close.push_back(std::move(plan));
      continue;
    }
    builder.check(plan);
    feasible += plan.feasible;
    checked.push_back(std::move(plan));
    if (feasible >= settings.max_grasp_attempts) return checked;
  }
  std::stable_sort(close.begin(), close.end(),
                   [](const GraspPlan& a, const GraspPlan& b) { return a.clearance > b.clearance; });
  for (GraspPlan& plan : close) {
    if (feasible >= settings.max_grasp_attempts) break;
    builder.check(plan);
    feasible += plan.feasible;
    checked.push_back(std::move(plan));
  }
  return checked;
}

std::string rejections(const std::vector<GraspPlan>& grasps) {
  // Grouped by reason, in the order first met: "the gripper hits 'lip' approaching: access and 17 more".
  std::vector<std::pair<std::string, std::vector<std::string>>> reasons;
  for (const auto& g : grasps) {
    if (g.feasible) continue;
    auto it = std::find_if(reasons.begin(), reasons.end(), [&](const auto& r) { return r.first == g.rejection; });
    if (it == reasons.end()) it = reasons.insert(reasons.end(), {g.rejection, {}});
    it->second.push_back(g.name);
  }
  std::string text;
  for (const auto& [reason, names] : reasons) {
    text += (text.empty() ? "" : "; ") + reason + ": " + names.front();
    if (names.size() > 1) text += " and " + std::to_string(names.size() - 1) + " more";
  }
  return text;
}

}  // namespace sda
