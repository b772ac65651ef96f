#include "common/costs/swept_volume.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/geometry/convex_hull.h"

namespace sda {
namespace {

// Evenly spread unit vectors (a Fibonacci sphere), the same on every run.
const std::vector<Eigen::Vector3d>& sweep_directions() {
  static const std::vector<Eigen::Vector3d> directions = [] {
    std::vector<Eigen::Vector3d> d;
    const double golden_angle = M_PI * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < kSweepDirections; ++i) {
      const double z = 1.0 - (2.0 * i + 1.0) / kSweepDirections;
      const double r = std::sqrt(1.0 - z * z);
      d.emplace_back(r * std::cos(golden_angle * i), r * std::sin(golden_angle * i), z);
    }
    return d;
  }();
  return directions;
}

double unwrap(double previous, double angle) { return previous + std::remainder(angle - previous, 2 * M_PI); }

}  // namespace

SweepGenerator::SweepGenerator(const std::vector<Eigen::Vector3d>& object_points) {
  const ConvexHull hull = convex_hull(object_points);
  if (hull.volume <= 0) throw std::invalid_argument("swept volume: the object's points span no volume");
  vertices_ = hull.vertices;
  hull_volume_ = hull.volume;
  for (const auto& v : vertices_) radius_ = std::max(radius_, v.norm());
  std::vector<std::vector<int>> adjacency(vertices_.size());
  for (const auto& t : hull.triangles)
    for (int i = 0; i < 3; ++i) adjacency[t[i]].push_back(t[(i + 1) % 3]);  // each edge once per side
  for (const auto& list : adjacency) {
    neighbour_begin_.push_back(static_cast<int>(neighbours_.size()));
    neighbours_.insert(neighbours_.end(), list.begin(), list.end());
  }
  neighbour_begin_.push_back(static_cast<int>(neighbours_.size()));
}

int SweepGenerator::support_vertex(const Eigen::Vector3d& direction, int start) const {
  // On a convex polytope every corner that is not farthest has a neighbour that reaches
  // farther (the simplex method's argument), so greedy ascent ends at the maximum.
  int at = start;
  double reach = vertices_[at].dot(direction);
  for (;;) {
    int next = -1;
    for (int i = neighbour_begin_[at]; i < neighbour_begin_[at + 1]; ++i) {
      const int n = neighbours_[i];
      const double r = vertices_[n].dot(direction);
      if (r > reach) {
        reach = r;
        next = n;
      }
    }
    if (next < 0) return at;
    at = next;
  }
}

Pose PoseWeighter::apply(const Pose& pose) {
  const Rpy rpy = rpy_from_quaternion(pose.orientation);
  if (!started_) {
    started_ = true;
    first_ = pose;
    first_rpy_ = unwrapped_rpy_ = rpy;
    return pose;
  }
  for (int i = 0; i < 3; ++i) unwrapped_rpy_[i] = unwrap(unwrapped_rpy_[i], rpy[i]);
  Pose weighted;
  weighted.position =
      first_.position +
      Eigen::Vector3d(weights_[0], weights_[1], weights_[2]).cwiseProduct(pose.position - first_.position);
  if (weights_[3] == 1 && weights_[4] == 1 && weights_[5] == 1) {
    weighted.orientation = pose.orientation;  // exactly the simulated rotation, no round trip through angles
  } else {
    Rpy w;
    for (int i = 0; i < 3; ++i) w[i] = first_rpy_[i] + weights_[3 + i] * (unwrapped_rpy_[i] - first_rpy_[i]);
    weighted.orientation = quaternion_from_rpy(w);
  }
  return weighted;
}

SweptVolumeAccumulator::SweptVolumeAccumulator(const SweepGenerator& generator, const PoseWeights* weights)
    : generator_(&generator),
      weighted_(weights != nullptr),
      weighter_(weights ? *weights : PoseWeights{1, 1, 1, 1, 1, 1}),
      best_support_(kSweepDirections, -INFINITY),
      best_point_(kSweepDirections),
      best_id_(kSweepDirections, -1),
      warm_vertex_(kSweepDirections, 0),
      local_reach_(kSweepDirections, 0),
      turned_at_(kSweepDirections, 0) {}

bool SweptVolumeAccumulator::moved_since_last_kept(const Pose& pose) const {
  // Bound on any corner's displacement: the translation plus the radius times the turn.
  const double reach = (pose.position - last_pose_.position).norm() +
                       generator_->radius() * pose.orientation.angularDistance(last_pose_.orientation);
  return reach >= kSweepPoseResolution;
}

void SweptVolumeAccumulator::add(const Pose& raw_pose) {
  const Pose pose = weighted_ ? weighter_.apply(raw_pose) : raw_pose;
  if (pose_count_ > 0 && !moved_since_last_kept(pose)) return;
  last_pose_ = pose;
  ratio_stale_ = true;
  if (exact_) {
    kept_.push_back(pose);
    if (kept_.size() * generator_->vertices().size() > kExactSweepPoints) {
      exact_ = false;  // too many points for one exact hull: switch to support points
      for (std::size_t i = 0; i < kept_.size(); ++i) update_support(kept_[i], static_cast<std::int64_t>(i));
      kept_.clear();
    }
  } else {
    update_support(pose, pose_count_);
  }
  ++pose_count_;
}

void SweptVolumeAccumulator::update_support(const Pose& pose, std::int64_t pose_index) {
  // A body turned by θ changes its support value in any direction by at most radius · θ, so
  // with the turn accumulated since a direction was last climbed, a bound on this pose's reach
  // proves most directions cannot improve without climbing: the result is unchanged.
  if (pose_index > 0) turned_ += support_pose_.orientation.angularDistance(pose.orientation);
  support_pose_ = pose;
  const auto& directions = sweep_directions();
  const Eigen::Matrix3d world_to_object = pose.orientation.toRotationMatrix().transpose();
  const auto& corners = generator_->vertices();
  const double radius = generator_->radius();
  const std::int64_t id_base = pose_index * static_cast<std::int64_t>(corners.size());
  for (int k = 0; k < kSweepDirections; ++k) {
    const double shift = pose.position.dot(directions[k]);
    if (pose_index > 0 && shift + local_reach_[k] + radius * (turned_ - turned_at_[k]) <= best_support_[k]) continue;
    const Eigen::Vector3d local = world_to_object * directions[k];
    const int v = warm_vertex_[k] = generator_->support_vertex(local, warm_vertex_[k]);
    local_reach_[k] = corners[v].dot(local);
    turned_at_[k] = turned_;
    if (shift + local_reach_[k] > best_support_[k]) {
      best_support_[k] = shift + local_reach_[k];
      best_point_[k] = pose * corners[v];
      best_id_[k] = id_base + v;
    }
  }
}

double SweptVolumeAccumulator::support_hull_volume() const {
  std::vector<int> order(kSweepDirections);
  for (int k = 0; k < kSweepDirections; ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return best_id_[a] < best_id_[b]; });
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < order.size(); ++i)
    if (i == 0 || best_id_[order[i]] != best_id_[order[i - 1]]) points.push_back(best_point_[order[i]]);
  return convex_hull_volume(points);
}

double SweptVolumeAccumulator::exact_volume() const {
  std::vector<Eigen::Vector3d> points;
  points.reserve(kept_.size() * generator_->vertices().size());
  for (const Pose& p : kept_)
    for (const auto& v : generator_->vertices()) points.push_back(p * v);
  return convex_hull_volume(points);
}

double SweptVolumeAccumulator::ratio() const {
  if (ratio_stale_) {
    if (pose_count_ < 2)
      ratio_ = 1.0;
    else if (exact_)
      ratio_ = std::max(1.0, exact_volume() / generator_->hull_volume());
    else
      ratio_ = std::max(1.0, support_hull_volume() / generator_->hull_volume());
    ratio_stale_ = false;
  }
  return ratio_;
}

double swept_volume(const SweepGenerator& generator, const std::vector<Pose>& poses, const PoseWeights* weights) {
  SweptVolumeAccumulator acc(generator, weights);
  for (const Pose& p : poses) acc.add(p);
  return acc.ratio();
}

double swept_volume_exact(const SweepGenerator& generator, const std::vector<Pose>& poses, const PoseWeights* weights) {
  if (poses.empty()) return 1.0;
  PoseWeighter weighter(weights ? *weights : PoseWeights{1, 1, 1, 1, 1, 1});
  std::vector<Eigen::Vector3d> points;
  for (const Pose& raw : poses) {
    const Pose p = weights ? weighter.apply(raw) : raw;
    for (const auto& v : generator.vertices()) points.push_back(p * v);
  }
  return std::max(1.0, convex_hull_volume(points) / generator.hull_volume());
}

}  // namespace sda
