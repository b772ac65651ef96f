#include "worker/simbody_simulator.h"

#include <chrono>
#include <cmath>
#include <deque>
#include <stdexcept>

#include "common/cost_tracker.h"
#include "worker/grasp_planner.h"
#include "worker/simbody_world.h"

namespace sda {

struct SimbodySimulator::Generators {
  std::vector<SweepGenerator> of_object;
};

namespace {

using Clock = std::chrono::steady_clock;

// True when no pose in the window is farther than the limits from the newest.
bool at_rest(const std::deque<std::vector<Pose>>& window, const SimulationSettings& s) {
  const std::vector<Pose>& newest = window.back();
  for (const auto& sample : window)
    for (std::size_t i = 0; i < newest.size(); ++i)
      if ((sample[i].position - newest[i].position).norm() > s.rest_distance ||
          sample[i].orientation.angularDistance(newest[i].orientation) > s.rest_angle)
        return false;
  return true;
}

// One integration run: steps to every recording time and to the grasp and release times.
class Run {
 public:
  Run(SimbodyWorld& world, const SimulationSettings& settings) : world_(world), integrator_(world.system()) {
    integrator_.setAccuracy(settings.accuracy);
    // Land exactly on every recording and event time, so that samples are integrated states
    // and the grasp switches on one. Letting it step freely and interpolate saved 3.5 % of the steps
    // at 6 objects and cost more at 2: not worth inexact samples.
    integrator_.setAllowInterpolation(false);
    integrator_.setMaximumStepSize(settings.max_step);
    integrator_.initialize(world.initial_state());
  }

  // Throws std::runtime_error when the integrator gives up.
  const SimTK::State& step_to(double t) {
    integrator_.stepTo(t);
    if (integrator_.isSimulationOver())
      throw std::runtime_error(integrator_.getTerminationReasonString(integrator_.getTerminationReason()));
    return integrator_.getState();
  }
  // Restarts integration from the current state with the grasp switched (initialize realises
  // the state, so a grasped object starts on its prescribed motion).
  void set_grasped(bool enabled) {
    SimTK::State state = integrator_.getState();
    world_.set_grasped(state, enabled);
    steps_before_ += integrator_.getNumStepsTaken();
    integrator_.initialize(state);
  }
  std::int64_t steps() const { return steps_before_ + integrator_.getNumStepsTaken(); }
  const SimTK::State& state() const { return integrator_.getState(); }

 private:
  SimbodyWorld& world_;
  SimTK::SemiExplicitEuler2Integrator integrator_;
  std::int64_t steps_before_ = 0;
};

// The stall check starts after this much simulated time, once the step count means something.
constexpr double kStallCheckAfter = 0.1;  // [s]

// Index of the first pose whose centre is outside the workspace, or -1.
int first_outside(const Scene& scene, const std::vector<Pose>& poses) {
  for (std::size_t i = 0; i < poses.size(); ++i)
    if (!scene.workspace.contains(poses[i].position)) return static_cast<int>(i);
  return -1;
}

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

Configuration perceived_configuration(const Scene& scene) {
  Configuration c;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    c.objects.push_back(static_cast<int>(i));
    c.poses.push_back(scene.objects[i].pose);
  }
  return c;
}

SimbodySimulator::SimbodySimulator(const Scene& scene, SimulationSettings settings)
    : scene_(&scene), settings_(settings), generators_(std::make_unique<Generators>()) {
  for (const auto& o : scene.objects) generators_->of_object.emplace_back(hull_points(o.shape));
}

SimbodySimulator::~SimbodySimulator() = default;

Outcome SimbodySimulator::simulate(const Job& job) const {
  const auto wall_start = Clock::now();
  Outcome out;
  out.job_id = job.id;
  out.record_interval = settings_.record_interval;
  const Configuration& config = job.configuration;

  int active_slot = -1;
  std::vector<int> passive_slots;
  std::vector<const SweepGenerator*> generators;
  for (std::size_t i = 0; i < config.objects.size(); ++i) {
    if (config.objects[i] == job.active) {
      active_slot = static_cast<int>(i);
    } else {
      passive_slots.push_back(static_cast<int>(i));
      generators.push_back(&generators_->of_object[config.objects[i]]);
      out.child.objects.push_back(config.objects[i]);
    }
  }
  if (active_slot < 0)
    throw std::invalid_argument("job " + std::to_string(job.id) + ": the active object is not in the configuration");

  // Paper Alg. 2, line 3: plan T1 and T2. No reachable grasp ends the step here.
  const std::vector<GraspPlan> grasps = plan_grasps(*scene_, config, job.active, settings_);
  const GraspPlan* grasp = nullptr;
  for (const auto& g : grasps)
    if (g.feasible && !grasp) grasp = &g;
  if (!grasp) {
    out.status = OutcomeStatus::planning_failure;
    for (const auto& g : grasps) out.message += (out.message.empty() ? "" : "; ") + g.name + ": " + g.rejection;
    out.child.poses.clear();
    for (int slot : passive_slots) out.child.poses.push_back(config.poses[slot]);
    out.stats.wall_time = seconds_since(wall_start);
    return out;
  }
  out.grasp = grasp->name;
  out.grasp_time = grasp->grasp_time;
  out.release_time = grasp->release_time;

  SimbodyWorld world(*scene_, config, settings_, grasp, job.active);
  CostTracker costs(generators, job.weights);
  const double dt = settings_.record_interval;
  const int rest_samples = static_cast<int>(std::lround(settings_.rest_window / dt));
  const int budget_every = std::max(1, static_cast<int>(std::lround(settings_.budget_check_interval / dt)));
  if (job.record_trajectories)
    for (int object : config.objects) out.trajectories.push_back({object, {}});

  // Only costs that never decrease can prove a budget exceeded before the end.
  const bool has_budget = (std::isfinite(job.budget) || job.live_budget) && is_monotone_cost(job.cost);
  auto budget = [&] { return job.live_budget ? std::min(job.budget, job.live_budget()) : job.budget; };
  std::deque<std::vector<Pose>> window;
  bool grasped = false, released = false;
  std::vector<Pose> last;
  auto sample = [&](const SimTK::State& state) {
    last = world.object_poses(state);
    std::vector<Pose> passive;
    for (int slot : passive_slots) passive.push_back(last[slot]);
    costs.add(passive);
    if (job.record_trajectories) {
      for (std::size_t i = 0; i < last.size(); ++i) out.trajectories[i].poses.push_back(last[i]);
      out.gripper_trajectory.push_back(world.gripper_pose(state));
    }
    window.push_back(passive);
    if (static_cast<int>(window.size()) > rest_samples + 1) window.pop_front();
  };
  auto displaced = [&](const Pose& now) {
    const Pose& planned = config.poses[active_slot];
    return (now.position - planned.position).norm() > settings_.active_moved_distance ||
           now.orientation.angularDistance(planned.orientation) > settings_.active_moved_angle;
  };
  auto left_workspace = [&]() -> int {
    for (std::size_t i = 0; i < last.size(); ++i) {
      const bool carried = static_cast<int>(i) == active_slot && grasped;
      if (!carried && !scene_->workspace.contains(last[i].position)) return static_cast<int>(i);
    }
    return -1;
  };

  try {
    Run run(world, settings_);
    sample(run.state());
    const double end_limit = grasp->release_time + settings_.max_settle_time;
    for (std::int64_t k = 1;; ++k) {
      const double t = k * dt;
      // Events off the recording grid get their own stop first.
      if (!grasped && grasp->grasp_time < t) {
        if (displaced(world.object_poses(run.step_to(grasp->grasp_time))[active_slot])) {
          out.status = OutcomeStatus::active_moved;
          out.message = "the active object was pushed before the grasp";
          break;
        }
        run.set_grasped(true);
        grasped = true;
      }
      if (!released && grasp->release_time < t) {
        run.step_to(grasp->release_time);
        run.set_grasped(false);
        released = true;
      }
      sample(run.step_to(t));
      out.stats.simulated_time = t;
      // Pushed out of tolerance already: it will not be where the grasp expects it.
      if (!grasped && displaced(last[active_slot])) {
        out.status = OutcomeStatus::active_moved;
        out.message = "the active object was pushed before the grasp";
        break;
      }
      if (t >= kStallCheckAfter && static_cast<double>(run.steps()) > settings_.max_step_rate * t) {
        out.status = OutcomeStatus::simulation_failed;
        out.message = "the integrator stalled (" + std::to_string(run.steps()) + " steps in " + std::to_string(t) +
                      " s): contact too stiff to resolve, e.g. an object crushed between the gripper and another";
        break;
      }
      if (const int gone = left_workspace(); gone >= 0) {
        out.status = OutcomeStatus::out_of_workspace;
        out.message = "'" + scene_->objects[config.objects[gone]].name + "' left the workspace";
        break;
      }
      if (has_budget && k % budget_every == 0 && costs.running(job.cost) > budget()) {
        out.status = OutcomeStatus::exceeds_budget;
        break;
      }
      // At rest only on samples after the release: dropping the object may disturb the others.
      if (released && t - grasp->release_time >= settings_.rest_window && at_rest(window, settings_)) break;
      if (t >= end_limit) {
        out.message = "not at rest after the settle limit";
        break;
      }
    }
    out.stats.steps = run.steps();
  } catch (const std::exception& e) {
    out.status = OutcomeStatus::simulation_failed;
    out.message = e.what();
  }
  out.costs = costs.costs();
  for (int slot : passive_slots) out.child.poses.push_back(last.empty() ? config.poses[slot] : last[slot]);
  out.stats.wall_time = seconds_since(wall_start);
  return out;
}

Outcome SimbodySimulator::settle(const Configuration& configuration) const {
  const auto wall_start = Clock::now();
  Outcome out;
  out.child.objects = configuration.objects;
  SimbodyWorld world(*scene_, configuration, settings_, nullptr, -1);
  const double dt = settings_.record_interval;
  const int rest_samples = static_cast<int>(std::lround(settings_.rest_window / dt));
  std::deque<std::vector<Pose>> window;
  std::vector<Pose> last = configuration.poses;
  try {
    Run run(world, settings_);
    for (std::int64_t k = 1;; ++k) {
      const double t = k * dt;
      last = world.object_poses(run.step_to(t));
      out.stats.simulated_time = t;
      if (const int gone = first_outside(*scene_, last); gone >= 0) {
        out.status = OutcomeStatus::unstable_start;
        out.message = "'" + scene_->objects[configuration.objects[gone]].name + "' left the workspace while settling";
        break;
      }
      window.push_back(last);
      if (static_cast<int>(window.size()) > rest_samples + 1) window.pop_front();
      if (static_cast<int>(window.size()) > rest_samples && at_rest(window, settings_)) break;
      if (t >= settings_.max_settle_time) {
        out.status = OutcomeStatus::unstable_start;
        out.message = "still moving after " + std::to_string(settings_.max_settle_time) + " s";
        break;
      }
    }
    out.stats.steps = run.steps();
  } catch (const std::exception& e) {
    out.status = OutcomeStatus::simulation_failed;
    out.message = e.what();
  }
  for (std::size_t i = 0; i < last.size() && out.status == OutcomeStatus::ok; ++i) {
    const double moved = (last[i].position - configuration.poses[i].position).norm();
    if (moved > settings_.unstable_distance || !scene_->workspace.contains(last[i].position)) {
      out.status = OutcomeStatus::unstable_start;
      out.message = "'" + scene_->objects[configuration.objects[i]].name + "' moved " +
                    std::to_string(std::lround(moved * 1000)) + " mm while settling";
    }
  }
  out.child.poses = last;
  out.stats.wall_time = seconds_since(wall_start);
  return out;
}

}  // namespace sda
