#include "worker/simulation/local_simulator.h"

#include <Eigen/Geometry>
#include <algorithm>

#include "common/costs/cost_tracker.h"
#include "common/scene/shape.h"
#include "worker/simulation/grasp_planner.h"
#include "worker/simulation/object_boxes.h"

namespace sda {
namespace {

constexpr double kCorridorSampleSpacing = 0.01;  // [m] between samples of the gripper's path

// `below` holds `above` up: it lies under it (its top no higher than above's bottom, within
// margin) and overlaps it horizontally.
bool holds_up(const Eigen::AlignedBox3d& below, const Eigen::AlignedBox3d& above, double margin) {
  if (below.max().z() > above.min().z() + margin) return false;
  if (above.min().z() - below.max().z() > margin) return false;
  for (int k = 0; k < 2; ++k)
    if (below.max()[k] <= above.min()[k] || below.min()[k] >= above.max()[k]) return false;
  return true;
}

// Adds, transitively, every slot that holds a slot of `set` up.
void add_support(const std::vector<Eigen::AlignedBox3d>& boxes, double margin, std::vector<bool>& set) {
  for (bool added = true; added;) {
    added = false;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      if (set[i]) continue;
      for (std::size_t j = 0; j < boxes.size() && !set[i]; ++j)
        if (set[j] && holds_up(boxes[i], boxes[j], margin)) set[i] = added = true;
    }
  }
}

// Adds to `set` every slot within margin of a slot in `seeds`, and then everything below that
// holds any slot of `set` up.
void grow(const std::vector<Eigen::AlignedBox3d>& boxes, const std::vector<int>& seeds, double margin,
          std::vector<bool>& set) {
  for (int seed : seeds)
    for (std::size_t i = 0; i < boxes.size(); ++i)
      if (within(boxes[i], boxes[seed], margin)) set[i] = true;
  add_support(boxes, margin, set);
}

// The influence set of removing slot x, by slot (x itself not marked), from the slots' boxes.
std::vector<bool> influence_slots(const Scene& scene, const Configuration& configuration, int x,
                                  const std::vector<Eigen::AlignedBox3d>& boxes, const SimulationSettings& settings,
                                  double margin) {
  const int active = configuration.objects[x];
  std::vector<bool> set(boxes.size(), false);
  for (std::size_t i = 0; i < boxes.size(); ++i)
    if (static_cast<int>(i) != x && within(boxes[i], boxes[x], margin)) set[i] = true;
  // The corridor: the paddle all along its path, and the carried object from the grasp on, for
  // every candidate the simulation may fall back to.
  const auto paddle = hull_points(scene.gripper.box);
  for (const GraspPlan& grasp : plan_grasps(scene, configuration, active, settings)) {
    if (!grasp.feasible) continue;
    const double length = grasp.path.duration() * std::max(scene.gripper.speed, settings.free_space_speed);
    const int samples = std::max(2, static_cast<int>(length / kCorridorSampleSpacing));
    for (int s = 0; s <= samples; ++s) {
      const double t = grasp.release_time * s / samples;
      const Eigen::Vector3d at = grasp.path.position(t);
      Pose paddle_pose;
      paddle_pose.position = at;
      paddle_pose.orientation = grasp.paddle_orientation;
      Eigen::AlignedBox3d swept;
      for (const auto& p : transformed(paddle, paddle_pose)) swept.extend(p);
      Eigen::AlignedBox3d carried;  // empty before the grasp
      if (t > grasp.grasp_time) carried = boxes[x].translated(at - grasp.grasp_position);
      for (std::size_t i = 0; i < boxes.size(); ++i)
        if (!set[i] && static_cast<int>(i) != x &&
            (within(boxes[i], swept, margin) || (!carried.isEmpty() && within(boxes[i], carried, margin))))
          set[i] = true;
    }
  }
  add_support(boxes, margin, set);
  set[x] = false;
  return set;
}

// What fixes the gripper's motions for removing `active` from `around`: every feasible
// candidate's orientation and path, in order. Empty when no grasp is feasible.
std::vector<double> grasp_fingerprint(const Scene& scene, const Configuration& around, int active,
                                      const SimulationSettings& settings) {
  std::vector<double> key;
  for (const GraspPlan& grasp : plan_grasps(scene, around, active, settings)) {
    if (!grasp.feasible) continue;
    const std::vector<double> path = grasp.path.fingerprint();
    key.insert(key.end(), path.begin(), path.end());
    const auto& q = grasp.paddle_orientation.coeffs();
    key.insert(key.end(), q.data(), q.data() + 4);
    key.insert(key.end(), grasp.grasp_position.data(), grasp.grasp_position.data() + 3);
    key.push_back(grasp.grasp_time);
    key.push_back(grasp.release_time);
  }
  return key;
}

}  // namespace

std::vector<int> influence_set(const Scene& scene, const Configuration& configuration, int active,
                               const SimulationSettings& settings, double margin) {
  const int x = slot_of(configuration, active);
  if (x < 0) return {};  // not in the configuration: nothing to reach
  const std::vector<bool> set =
      influence_slots(scene, configuration, x, object_boxes(scene, configuration), settings, margin);
  std::vector<int> objects;
  for (std::size_t i = 0; i < set.size(); ++i)
    if (set[i]) objects.push_back(configuration.objects[i]);
  return objects;
}

LocalSimulator::LocalSimulator(const Scene& scene, const Simulator& inner, SimulationSettings simulation,
                               LocalitySettings locality)
    : scene_(scene), inner_(inner), simulation_(simulation), locality_(locality) {}

Outcome LocalSimulator::simulate(const Job& job) const {
  const Configuration& c = job.configuration;
  const int n = static_cast<int>(c.objects.size());
  const int x = slot_of(c, job.active);
  ++jobs_;
  configuration_objects_ += n;
  if (x < 0) return inner_.simulate(job);  // the inner simulator reports the bad job
  const std::vector<Eigen::AlignedBox3d> boxes = object_boxes(scene_, c);
  std::vector<bool> set = influence_slots(scene_, c, x, boxes, simulation_, locality_.margin);
  set[x] = true;
  const std::vector<double> path =
      locality_.cache_entries == 0 || job.record_trajectories
          ? std::vector<double>{}
          : grasp_fingerprint(scene_, job.context.objects.empty() ? c : merged(c, job.context), job.active,
                              simulation_);

  for (int run = 0;; ++run) {
    if (std::all_of(set.begin(), set.end(), [](bool b) { return b; }) || run > locality_.max_widenings) {
      if (run > 0) ++whole_;
      Outcome whole = simulate_cached(job, path);
      whole.stats.objects_simulated = n;
      whole.stats.local_runs = run + 1;
      objects_ += n;
      return whole;
    }
    Job local = job;
    local.configuration = {};
    local.context = {};
    for (int i = 0; i < n; ++i) {
      Configuration& into = set[i] ? local.configuration : local.context;
      into.objects.push_back(c.objects[i]);
      into.poses.push_back(c.poses[i]);
    }
    local.context = merged(local.context, job.context);
    Outcome out = simulate_cached(local, path);

    // The certificate. (a) Boundary objects (simulated, within margin of a left-out one) ended
    // at rest. (b) No object that moved came, between where it started and where it ended,
    // within margin of a left-out one: a disturbance that travels (a falling panel, a rolling
    // can) must not reach what was left out.
    // (c) Nothing fell out: a fall's path is not followed, so it might have reached anything.
    if (!out.dropped.empty()) {
      ++widenings_;
      std::fill(set.begin(), set.end(), true);
      continue;
    }
    std::vector<int> reached;  // slots to grow the set around
    for (std::size_t k = 0; k < out.child.objects.size(); ++k) {
      const int slot = slot_of(c, out.child.objects[k]);
      const Pose& from = c.poses[slot];
      const Pose& to = out.child.poses[k];
      if (stayed_at_rest(from, to, locality_)) continue;
      const Eigen::AlignedBox3d travelled = boxes[slot].merged(object_box(scene_, c.objects[slot], to));
      for (int i = 0; i < n; ++i)
        if (!set[i] &&
            (within(boxes[slot], boxes[i], locality_.margin) || within(travelled, boxes[i], locality_.margin))) {
          reached.push_back(slot);
          set[i] = true;  // what it reached joins the set
        }
    }
    if (!reached.empty()) {
      ++widenings_;
      grow(boxes, reached, locality_.margin, set);
      continue;
    }

    // Certified: the left-out objects stayed where they were, at rest.
    Configuration left_out;
    for (int i = 0; i < n; ++i)
      if (!set[i]) {
        left_out.objects.push_back(c.objects[i]);
        left_out.poses.push_back(c.poses[i]);
      }
    add_resting_objects(out, left_out);
    if (!left_out.objects.empty()) {
      out.costs.swept_volume = std::max(out.costs.swept_volume, 1.0);
      out.costs.weighted_swept_volume = std::max(out.costs.weighted_swept_volume, 1.0);
    }
    const int simulated = static_cast<int>(local.configuration.objects.size());
    out.stats.objects_simulated = simulated;
    out.stats.local_runs = run + 1;
    objects_ += simulated;
    if (simulated < n) ++local_;
    return out;
  }
}

Outcome LocalSimulator::simulate_cached(const Job& run, const std::vector<double>& path) const {
  if (path.empty()) return inner_.simulate(run);
  std::vector<double> key = path;
  key.push_back(run.active);
  key.insert(key.end(), run.weights.begin(), run.weights.end());
  append_exact(key, run.configuration);
  {
    const std::lock_guard<std::mutex> lock(cache_mutex_);
    const auto hit = cache_.find(key);
    if (hit != cache_.end() && !(is_monotone_cost(run.cost) && hit->second.costs.value(run.cost) > run.budget)) {
      ++reused_;
      Outcome out = hit->second;
      out.job_id = run.id;
      return out;
    }
  }
  Outcome out = inner_.simulate(run);
  if (out.status != OutcomeStatus::exceeds_budget) {
    const std::lock_guard<std::mutex> lock(cache_mutex_);
    if (cache_.size() < locality_.cache_entries) cache_.emplace(std::move(key), out);
  }
  return out;
}

LocalSimulator::Counters LocalSimulator::counters() const {
  return {jobs_, local_, widenings_, whole_, objects_, configuration_objects_, reused_};
}

}  // namespace sda
