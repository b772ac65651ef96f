#include "worker/simulation/engine_simulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <map>
#include <stdexcept>

#include "common/costs/cost_tracker.h"
#include "common/scene/depenetration.h"
#include "common/scene/drop_cost.h"
#include "worker/simulation/grasp_planner.h"

namespace sda {

// What each scene object needs of its shape in every removal, computed once.
struct EngineSimulator::Generators {
  std::vector<SweepGenerator> of_object;
  std::vector<double> resting_height;  // [m] for drop costs (common/scene/drop_cost.h)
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

// The stall check starts after this much simulated time, once the step count means something.
constexpr double kStallCheckAfter = 0.1;  // [s]

// Index of the first pose whose centre is outside the workspace, or -1.
int first_outside(const Scene& scene, const std::vector<Pose>& poses) {
  for (std::size_t i = 0; i < poses.size(); ++i)
    if (!scene.workspace.contains(poses[i].position)) return static_cast<int>(i);
  return -1;
}

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Where a job's objects stand in its configuration.
struct JobSlots {
  int active = -1;
  std::vector<int> passive;
};

JobSlots slots_of(const Job& job) {
  JobSlots slots;
  for (std::size_t i = 0; i < job.configuration.objects.size(); ++i) {
    if (job.configuration.objects[i] == job.active)
      slots.active = static_cast<int>(i);
    else
      slots.passive.push_back(static_cast<int>(i));
  }
  if (slots.active < 0)
    throw std::invalid_argument("job " + std::to_string(job.id) + ": the active object is not in the configuration");
  return slots;
}

// One removal along a feasible grasp (paper Alg. 2, lines 4-9): integrates, samples every
// record interval, and stops at the first of its stop conditions. Fills the outcome it is given.
class Removal {
 public:
  Removal(const PhysicsEngine& engine, const Scene& scene, const SimulationSettings& settings, const Job& job,
          const JobSlots& slots, const GraspPlan& grasp, std::vector<const SweepGenerator*> generators,
          const std::vector<Drop>& falls, Outcome& out)
      : engine_(engine),
        scene_(scene),
        settings_(settings),
        job_(job),
        slots_(slots),
        grasp_(grasp),
        falls_(falls),
        out_(out),
        costs_(std::move(generators), job.weights),
        rest_samples_(static_cast<int>(std::lround(settings.rest_window / settings.record_interval))),
        blocked_samples_(static_cast<int>(std::lround(settings.blocked_time / settings.record_interval))),
        budget_every_(
            std::max(1, static_cast<int>(std::lround(settings.budget_check_interval / settings.record_interval)))),
        // Only costs that never decrease can prove a budget exceeded before the end.
        has_budget_((std::isfinite(job.budget) || job.live_budget) && is_monotone_cost(job.cost)) {
    if (!falls.empty()) {
      std::vector<double> drop_costs;
      for (const Drop& d : falls) drop_costs.push_back(d.cost);
      costs_.set_drop_costs(std::move(drop_costs));
    }
    fell_.assign(job.configuration.objects.size(), false);
    out_.grasp = grasp.name;
    out_.grasp_time = grasp.grasp_time;
    out_.release_time = grasp.release_time;
    if (job.record_trajectories)
      for (int object : job.configuration.objects) out_.trajectories.push_back({object, {}});
  }

  void run() {
    try {
      world_ = engine_.world(scene_, job_.configuration, settings_, &grasp_, job_.active);
      sample();
      for (std::int64_t k = 1; !step(k); ++k) {
      }
      out_.stats.steps = world_->steps();
    } catch (const std::exception& e) {
      out_.status = OutcomeStatus::simulation_failed;
      out_.message = e.what();
    }
    // Only a step carried out loses what fell. A budget-stopped one proves only its running
    // bound, over the pile as it stood (what fell so far is counted there); a failed one costs
    // infinity. Both keep every passive object in the child, and report no falls.
    const bool carried_out = out_.status == OutcomeStatus::ok;
    out_.costs = out_.status == OutcomeStatus::exceeds_budget ? costs_.running_costs() : costs_.costs();
    out_.child.objects.clear();
    for (int slot : slots_.passive) {
      if (fell_[slot] && carried_out) continue;
      out_.child.objects.push_back(job_.configuration.objects[slot]);
      out_.child.poses.push_back(last_.empty() ? job_.configuration.poses[slot] : last_[slot]);
    }
    if (!carried_out) out_.dropped.clear();
  }

  // A robot that feels the approach blocked backs off and tries its next grasp: blocked by the
  // force limit, or by contact too stiff to integrate, before it has grasped.
  bool blocked_on_approach() const { return !grasped_ && (out_.status == OutcomeStatus::gripper_blocked || stalled_); }

 private:
  // Integrates to sample k; true when the removal stops there.
  bool step(std::int64_t k) {
    const double t = static_cast<double>(k) * settings_.record_interval;
    if (pass_events_before(t)) return true;
    world_->step_to(t);
    sample();
    out_.stats.simulated_time = t;
    return stops_at(k, t);
  }

  // The grasp and the release fall off the recording grid: each gets its own stop first.
  // True when the active object was pushed out of place before the grasp.
  bool pass_events_before(double t) {
    if (!grasped_ && grasp_.grasp_time < t) {
      world_->step_to(grasp_.grasp_time);
      if (displaced(world_->object_poses()[slots_.active]))
        return stop(OutcomeStatus::active_moved, "the active object was pushed before the grasp");
      world_->set_grasped(true);
      grasped_ = true;
    }
    if (!released_ && grasp_.release_time < t) {
      world_->step_to(grasp_.release_time);
      world_->set_grasped(false);
      released_ = true;
    }
    return false;
  }

  // The stop conditions after sample k (time t), in order; the first that holds ends the removal.
  bool stops_at(std::int64_t k, double t) {
    if (job_.abandon && job_.abandon->load()) return stop(OutcomeStatus::simulation_failed, "abandoned: stopping");
    // A robot stops once it feels the limit for longer than an impact lasts, before it can
    // push anything further.
    over_limit_ = force_ > scene_.gripper.force_limit ? over_limit_ + 1 : 0;
    if (over_limit_ > blocked_samples_)
      return stop(OutcomeStatus::gripper_blocked,
                  "the gripper was blocked: " + std::to_string(std::lround(force_)) + " N on it, past its " +
                      std::to_string(std::lround(scene_.gripper.force_limit)) + " N limit");
    // Pushed out of tolerance already: it will not be where the grasp expects it.
    if (!grasped_ && displaced(last_[slots_.active]))
      return stop(OutcomeStatus::active_moved, "the active object was pushed before the grasp");
    if (t >= kStallCheckAfter && static_cast<double>(world_->steps()) > settings_.max_step_rate * t) {
      stalled_ = true;
      return stop(OutcomeStatus::simulation_failed,
                  "the integrator stalled (" + std::to_string(world_->steps()) + " steps in " + std::to_string(t) +
                      " s): contact too stiff to resolve, e.g. an object crushed between the gripper and another");
    }
    for (int gone = left_workspace(); gone >= 0; gone = left_workspace()) {
      const int object = job_.configuration.objects[gone];
      if (job_.drops != DropPolicy::finite || gone == slots_.active)
        return stop(OutcomeStatus::out_of_workspace, "'" + scene_.objects[object].name + "' left the workspace");
      fall_out(gone);
    }
    if (has_budget_ && k % budget_every_ == 0 && costs_.running(job_.cost) > budget())
      return stop(OutcomeStatus::exceeds_budget, "");
    // At rest only on samples after the release: dropping the object may disturb the others.
    if (released_ && t - grasp_.release_time >= settings_.rest_window && at_rest(window_, settings_)) return true;
    if (t >= grasp_.release_time + settings_.max_settle_time)
      return stop(OutcomeStatus::ok, "not at rest after the settle limit");
    return false;
  }

  // With finite drops: a passive object fell out of the workspace. It leaves the pile; its drop
  // cost counts, measured from where it started; its pose is frozen where it left, so that it
  // counts as at rest and the removal ends when the pile does.
  void fall_out(int slot) {
    fell_[slot] = true;
    frozen_[slot] = last_[slot];
    const auto at = std::find(slots_.passive.begin(), slots_.passive.end(), slot) - slots_.passive.begin();
    costs_.drop(static_cast<std::size_t>(at));
    out_.dropped.push_back(falls_[static_cast<std::size_t>(at)]);
    out_.dropped.back().left_at = frozen_[slot];
    for (std::vector<Pose>& sample : window_) sample[static_cast<std::size_t>(at)] = frozen_[slot];
  }

  bool stop(OutcomeStatus status, std::string message) {
    out_.status = status;
    out_.message = std::move(message);
    return true;
  }

  void sample() {
    last_ = world_->object_poses();
    for (const auto& [slot, pose] : frozen_) last_[slot] = pose;
    force_ = world_->gripper_contact_force(grasped_ && !released_);
    out_.stats.peak_gripper_force = std::max(out_.stats.peak_gripper_force, force_);
    std::vector<Pose> passive;
    for (int slot : slots_.passive) passive.push_back(last_[slot]);
    costs_.add(passive);
    if (job_.record_trajectories) {
      for (std::size_t i = 0; i < last_.size(); ++i) out_.trajectories[i].poses.push_back(last_[i]);
      out_.gripper_trajectory.push_back(world_->gripper_pose());
    }
    window_.push_back(passive);
    if (static_cast<int>(window_.size()) > rest_samples_ + 1) window_.pop_front();
  }

  bool displaced(const Pose& now) const {
    const Pose& planned = job_.configuration.poses[slots_.active];
    return (now.position - planned.position).norm() > settings_.active_moved_distance ||
           now.orientation.angularDistance(planned.orientation) > settings_.active_moved_angle;
  }

  // Slot of the first object outside the workspace, the carried one and those that fell out
  // excepted, or -1.
  int left_workspace() const {
    for (std::size_t i = 0; i < last_.size(); ++i) {
      const bool carried = static_cast<int>(i) == slots_.active && grasped_;
      if (!carried && !fell_[i] && !scene_.workspace.contains(last_[i].position)) return static_cast<int>(i);
    }
    return -1;
  }

  double budget() const { return job_.live_budget ? std::min(job_.budget, job_.live_budget()) : job_.budget; }

  const PhysicsEngine& engine_;
  const Scene& scene_;
  const SimulationSettings& settings_;
  const Job& job_;
  const JobSlots& slots_;
  const GraspPlan& grasp_;
  const std::vector<Drop>& falls_;  // per passive object, what its fall would be; empty without finite drops
  Outcome& out_;
  std::unique_ptr<PhysicsWorld> world_;  // built by run()
  CostTracker costs_;
  const int rest_samples_;
  const int blocked_samples_;
  const int budget_every_;
  const bool has_budget_;
  std::deque<std::vector<Pose>> window_;  // the passive objects' poses over the rest window
  std::vector<Pose> last_;                // every object's pose at the last sample
  double force_ = 0;                      // [N] the net contact force on the gripper there
  int over_limit_ = 0;                    // samples in a row, up to the last, with force_ past the limit
  bool grasped_ = false, released_ = false;
  bool stalled_ = false;        // stopped by max_step_rate
  std::vector<bool> fell_;      // per slot: fell out of the workspace (finite drops)
  std::map<int, Pose> frozen_;  // slot → where it left the workspace
};

}  // namespace

EngineSimulator::EngineSimulator(const Scene& scene, SimulationSettings settings, std::unique_ptr<PhysicsEngine> engine)
    : scene_(&scene), settings_(settings), engine_(std::move(engine)), generators_(std::make_unique<Generators>()) {
  for (const auto& o : scene.objects) {
    generators_->of_object.emplace_back(hull_points(o.shape));
    generators_->resting_height.push_back(resting_height(o.shape));
  }
}

EngineSimulator::~EngineSimulator() = default;

Outcome EngineSimulator::simulate(const Job& job) const {
  // The whole job, grasp planning and the cost tracker included: what throws is this job's
  // failure (weights of 1e300 overflow the weighted hull), never the process's.
  try {
    return simulate_unguarded(job);
  } catch (const std::exception& e) {
    Outcome out = failed_outcome(job, e.what());
    out.record_interval = settings_.record_interval;
    return out;
  }
}

Outcome EngineSimulator::simulate_unguarded(const Job& job) const {
  if (job.engine != engine_->kind())
    throw std::invalid_argument("job " + std::to_string(job.id) + " asks for " + std::string(to_string(job.engine)) +
                                ", and this simulator runs " + std::string(to_string(engine_->kind())));
  const auto wall_start = Clock::now();
  Outcome out;
  out.job_id = job.id;
  out.record_interval = settings_.record_interval;
  const JobSlots slots = slots_of(job);
  for (int slot : slots.passive) out.child.objects.push_back(job.configuration.objects[slot]);

  // Paper Alg. 2, line 3: plan T1 and T2. No reachable grasp ends the step here.
  const Configuration& around =
      job.context.objects.empty() ? job.configuration : merged(job.configuration, job.context);
  const std::vector<GraspPlan> grasps = plan_grasps(*scene_, around, job.active, settings_);
  std::vector<const GraspPlan*> feasible;
  for (const auto& g : grasps)
    if (g.feasible) feasible.push_back(&g);
  const auto unsimulated = [&](OutcomeStatus status, std::string message) {
    out.status = status;
    out.message = std::move(message);
    for (int slot : slots.passive) out.child.poses.push_back(job.configuration.poses[slot]);
    out.stats.wall_time = seconds_since(wall_start);
    return out;
  };
  if (feasible.empty()) return unsimulated(OutcomeStatus::planning_failure, rejections(grasps));
  std::vector<const SweepGenerator*> generators;
  for (int slot : slots.passive) generators.push_back(&generators_->of_object[job.configuration.objects[slot]]);
  // With finite drops, each passive object's fall, should it leave the workspace: from where it
  // starts, whichever grasp is tried.
  std::vector<Drop> falls;
  if (job.drops == DropPolicy::finite)
    for (int slot : slots.passive) {
      const int object = job.configuration.objects[slot];
      const double h = fall_height(*scene_, generators_->resting_height[static_cast<std::size_t>(object)],
                                   job.configuration.poses[slot].position.z());
      falls.push_back({object, h, drop_cost(*scene_, object, h), {}});
    }
  // Each candidate in turn, each from the job's configuration: only the one that is not blocked
  // on its approach (or the last) has an effect on the scene (docs/simulation.md#fallback-when-an-approach-is-blocked).
  std::vector<GraspAttempt> given_up;
  for (std::size_t i = 0; i < feasible.size(); ++i) {
    const GraspPlan& grasp = *feasible[i];
    if (grasp.release_time > settings_.max_action_time) {
      out.attempts = given_up;
      return unsimulated(OutcomeStatus::simulation_failed,
                         "the removal would take " + std::to_string(grasp.release_time) +
                             " s of simulated time, past the " + std::to_string(settings_.max_action_time) +
                             " s cap (a very slow gripper or a very long path)");
    }
    const auto attempt_start = Clock::now();
    Outcome attempt = out;
    Removal removal(*engine_, *scene_, settings_, job, slots, grasp, generators, falls, attempt);
    removal.run();
    if (removal.blocked_on_approach() && i + 1 < feasible.size()) {
      given_up.push_back({grasp.name, attempt.status, attempt.message, seconds_since(attempt_start)});
      continue;
    }
    out = std::move(attempt);
    break;
  }
  out.attempts = std::move(given_up);
  out.stats.wall_time = seconds_since(wall_start);
  return out;
}

Outcome EngineSimulator::settle(const Configuration& configuration) const {
  const auto wall_start = Clock::now();
  Outcome out;
  out.child.objects = configuration.objects;
  const double dt = settings_.record_interval;
  const int rest_samples = static_cast<int>(std::lround(settings_.rest_window / dt));
  std::deque<std::vector<Pose>> window;
  std::vector<Pose> last = configuration.poses;
  try {
    SimulationSettings settling = settings_;  // overlaps pushed apart gently (the setting's comment)
    settling.point_damping_ratio = settings_.point_settle_damping_ratio;
    Configuration start = configuration;
    if (settings_.settle_kept_overlap >= 0) {
      std::call_once(depenetrator_made_, [&] { depenetrator_ = std::make_unique<Depenetrator>(*scene_); });
      start.poses = (*depenetrator_)(configuration.objects, configuration.poses, settings_.settle_kept_overlap).poses;
    }
    const std::unique_ptr<PhysicsWorld> world = engine_->world(*scene_, start, settling, nullptr, -1);
    for (std::int64_t k = 1;; ++k) {
      const double t = k * dt;
      world->step_to(t);
      last = world->object_poses();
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
    out.stats.steps = world->steps();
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
