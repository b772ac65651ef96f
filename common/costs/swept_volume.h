// Swept convex volume of one object along a pose trajectory (paper Alg. 1), normalised by the
// object's own hull volume, optionally with the 6-D pose weights of c_w (paper eq. 4).
//
// Two paths, chosen by size:
// - exact: one convex_hull_3 over every hull corner at every kept pose, while corners × poses
//   stays within kExactSweepPoints (a box over 512 poses);
// - support hull, beyond that: a rotating object's exact swept hull has nearly as many corners
//   as input points (400 poses × 2,000 corners gave 310,000 and took 2.6 s), so instead, for
//   each of kSweepDirections fixed directions, the point that reaches farthest along it over all
//   poses is kept (found by hill-climbing the generator's hull graph from the previous pose's
//   answer), and the volume is the hull of those points over the object's exact hull volume.
//   Every point it uses is an input point, so it never exceeds the exact value; measured at most
//   3 % below it for tumbling cans and ellipsoids (tests/common/costs/swept_volume_test.cc); chaos
//   alone spreads a simulated cost by 8–20 % (docs/simulation.md, "Measured behaviour").
// Poses whose every corner moved less than kSweepPoseResolution since the last kept pose are
// skipped: resting objects jitter at the micrometre level. The accumulator is incremental, so
// a simulation can watch its running cost.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "common/costs/cost_kind.h"
#include "common/geometry/pose.h"

namespace sda {

inline constexpr int kSweepDirections = 512;
inline constexpr std::size_t kExactSweepPoints = 4096;
inline constexpr double kSweepPoseResolution = 5e-5;  // [m]

// An object's hull corners and their edge graph, in the object frame: built once per object.
class SweepGenerator {
 public:
  // Throws std::invalid_argument when the points span no volume.
  explicit SweepGenerator(const std::vector<Eigen::Vector3d>& object_points);

  const std::vector<Eigen::Vector3d>& vertices() const { return vertices_; }
  double hull_volume() const { return hull_volume_; }
  double radius() const { return radius_; }  // farthest corner from the origin [m]
  // The corner farthest along `direction` (object frame), climbing from corner `start`.
  int support_vertex(const Eigen::Vector3d& direction, int start) const;

 private:
  std::vector<Eigen::Vector3d> vertices_;
  std::vector<int> neighbour_begin_;  // corner i's neighbours: neighbours_[begin[i] .. begin[i+1])
  std::vector<int> neighbours_;
  double hull_volume_ = 0;
  double radius_ = 0;
};

// Applies c_w's weighting p0 + diag(w)(p − p0) to a stream of poses. Angles are roll, pitch,
// yaw, unwrapped along the stream, so an object that rolls over is not folded back by 2π.
class PoseWeighter {
 public:
  explicit PoseWeighter(const PoseWeights& weights) : weights_(weights) {}
  Pose apply(const Pose& pose);

 private:
  PoseWeights weights_;
  bool started_ = false;
  Pose first_;
  Rpy first_rpy_{}, unwrapped_rpy_{};
};

class SweptVolumeAccumulator {
 public:
  // `generator` is borrowed and must outlive the accumulator; `weights` null means c_v.
  explicit SweptVolumeAccumulator(const SweepGenerator& generator, const PoseWeights* weights = nullptr);

  void add(const Pose& pose);
  // vol(hull over all poses so far) / vol(hull at the first pose); 1 before two poses, never below 1.
  double ratio() const;

 private:
  bool moved_since_last_kept(const Pose& pose) const;
  void update_support(const Pose& pose, std::int64_t pose_index);
  double support_hull_volume() const;
  double exact_volume() const;

  const SweepGenerator* generator_;
  bool weighted_;
  PoseWeighter weighter_;
  std::vector<Pose> kept_;       // the (weighted) poses that moved, while on the exact path
  bool exact_ = true;            // still within kExactSweepPoints
  std::int64_t pose_count_ = 0;  // poses kept
  Pose last_pose_;
  std::vector<double> best_support_;         // per direction: the farthest reach so far [m]
  std::vector<Eigen::Vector3d> best_point_;  // the world point that reached it
  std::vector<std::int64_t> best_id_;        // pose index × vertices + corner, to drop duplicates
  std::vector<int> warm_vertex_;             // per direction: the support corner when last climbed
  std::vector<double> local_reach_;          // per direction: that corner's reach in the object frame [m]
  std::vector<double> turned_at_;            // per direction: turned_ when last climbed [rad]
  double turned_ = 0;                        // rotation path length over the support poses [rad]
  Pose support_pose_;                        // the last pose given to update_support
  mutable bool ratio_stale_ = false;
  mutable double ratio_ = 1;
};

// The whole trajectory at once; `weights` null means c_v, else c_w.
double swept_volume(const SweepGenerator& generator, const std::vector<Pose>& poses,
                    const PoseWeights* weights = nullptr);
// Reference: one exact CGAL hull over every corner at every pose. Slow; for tests and checks.
double swept_volume_exact(const SweepGenerator& generator, const std::vector<Pose>& poses,
                          const PoseWeights* weights = nullptr);

}  // namespace sda
