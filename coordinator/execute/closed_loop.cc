#include "coordinator/execute/closed_loop.h"

#include <algorithm>
#include <chrono>
#include <map>

#include "common/costs/cost_kind.h"
#include "common/search/events.h"
#include "common/search/pose_sampling.h"
#include "common/search/seeded_random.h"

namespace sda {
namespace {

using Clock = std::chrono::steady_clock;

bool contains(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

// The configuration with every object outside the workspace taken out (and named in `lost`).
Configuration without_lost(const Scene& scene, const Configuration& c, std::vector<int>& lost) {
  Configuration kept;
  for (std::size_t i = 0; i < c.objects.size(); ++i) {
    if (scene.workspace.contains(c.poses[i].position)) {
      kept.objects.push_back(c.objects[i]);
      kept.poses.push_back(c.poses[i]);
    } else {
      lost.push_back(c.objects[i]);
    }
  }
  return kept;
}

// The world after an interrupted action: what left the workspace is lost, the rest comes to rest
// from where it was. The velocities at the interruption are not carried over.
Configuration come_to_rest(const Scene& scene, const Simulator& world, Configuration c, std::vector<int>& lost) {
  for (int round = 0; round < 3; ++round) {  // an object may leave while the rest settles
    c = without_lost(scene, c, lost);
    if (c.objects.empty()) return c;
    const Outcome settled = world.settle(c);
    c.poses = settled.child.poses;
    if (settled.status == OutcomeStatus::ok) return c;
  }
  return without_lost(scene, c, lost);
}

// Every object's last recorded pose; the configuration itself where nothing was recorded.
Configuration last_poses(const Configuration& start, const Outcome& o) {
  Configuration c = start;
  for (const auto& t : o.trajectories)
    for (std::size_t i = 0; i < c.objects.size(); ++i)
      if (c.objects[i] == t.object && !t.poses.empty()) c.poses[i] = t.poses.back();
  return c;
}

struct WorldRemoval {
  Attempt attempt;
  Configuration next;
  bool removed = false;  // the object is out of the pile
  bool changed = false;  // the world is not as it was
  std::vector<int> lost;
};

WorldRemoval remove_in_world(const Scene& scene, const Simulator& world, const Configuration& now, int object,
                             const ExecutionSettings& settings) {
  Job job;
  job.id = 1;
  job.configuration = now;
  job.active = object;
  job.cost = settings.planner.cost;
  job.weights = settings.planner.weights;
  job.engine = settings.planner.engine;
  job.record_trajectories = true;  // the active object's pose when the removal fails
  const Outcome o = world.simulate(job);
  WorldRemoval r;
  r.attempt = {object, o.status, o.message, o.costs.value(settings.planner.cost)};
  switch (o.status) {
    case OutcomeStatus::ok:
    case OutcomeStatus::exceeds_budget:  // no budget is set: cannot happen
      r.removed = r.changed = true;
      r.next = o.child;
      break;
    case OutcomeStatus::planning_failure:
    case OutcomeStatus::unstable_start:
      r.next = now;  // the robot found no way in: nothing was touched
      break;
    case OutcomeStatus::out_of_workspace: {
      // The action goes on; the object that left is lost. Grasped by then, the active object is out.
      Configuration at_stop = last_poses(now, o);
      r.removed = o.grasp_time <= o.stats.simulated_time;
      if (r.removed) at_stop = without(at_stop, object);
      r.next = come_to_rest(scene, world, at_stop, r.lost);
      r.changed = true;
      break;
    }
    default:  // active_moved, gripper_blocked, simulation_failed: the robot backs off
      r.next = come_to_rest(scene, world, last_poses(now, o), r.lost);
      r.changed = !o.trajectories.empty();
      if (!r.changed) r.next = now;
      break;
  }
  if (contains(r.lost, object)) r.removed = true;
  return r;
}

// Dropped, fell and tipped between two worlds; `removed` left as the robot took it.
void count_events(const Configuration& before, const Configuration& after, int removed, ExecutedStep& step) {
  for (std::size_t i = 0; i < before.objects.size(); ++i) {
    const int object = before.objects[i];
    if (object == removed || contains(step.dropped, object)) continue;
    const auto it = std::find(after.objects.begin(), after.objects.end(), object);
    if (it == after.objects.end()) continue;  // lost: counted from the removal's list
    const Pose& a = before.poses[i];
    const Pose& b = after.poses[static_cast<std::size_t>(it - after.objects.begin())];
    if (fell(a, b) && !contains(step.fell, object)) step.fell.push_back(object);
    if (tipped(a, b) && !contains(step.tipped, object)) step.tipped.push_back(object);
  }
}

Configuration perceive(const Simulator& world, const Configuration& truth, const ExecutionSettings& settings,
                       SeededRandom& random, ExecutedStep& step) {
  if (!settings.perception_noise.any()) return truth;
  for (int draw = 0; draw < settings.perception_draws; ++draw) {
    const Outcome settled = world.settle(perturbed(truth, settings.perception_noise, random));
    if (settled.status == OutcomeStatus::ok) return settled.child;
    ++step.perception_redraws;
  }
  step.perceived_truth = true;
  return truth;
}

}  // namespace

Execution execute(const Scene& scene, const Configuration& truth, const Simulator& world, Policy& policy,
                  const ExecutionSettings& settings, const std::function<void(const ExecutedStep&)>& on_step) {
  const auto start = Clock::now();
  Execution run;
  Configuration now = truth;
  SeededRandom random(settings.seed);
  std::vector<int> open_loop_order;
  std::map<int, double> open_loop_predicted;  // each planned step's cost, by object
  bool decided_once = false;
  // Every step takes out at least one object or ends the run: at most one step per object.
  const std::size_t objects = truth.objects.size();
  for (std::size_t s = 0; s < objects && !now.objects.empty(); ++s) {
    ExecutedStep step;
    if (now.objects.size() == 1) {  // the last one: nothing is left to disturb
      step.removed = now.objects.front();
      step.attempts.push_back({step.removed, OutcomeStatus::ok, "last object, nothing left to disturb", 0});
      now = Configuration{};
    }
    std::vector<int> tried;
    const Configuration before = now;
    // Decide, try the choices in turn; after an attempt that disturbed the pile, perceive again.
    for (std::size_t round = 0; round <= objects && step.removed < 0 && !now.objects.empty(); ++round) {
      std::vector<int> preference;
      std::map<int, double> predicted;
      if (settings.replan || !decided_once) {
        const Configuration perceived = perceive(world, now, settings, random, step);
        const Decision d = policy.decide(perceived, !settings.replan);
        step.planning_time += d.planning_time;
        step.simulations += d.simulations;
        step.reused += d.reused;
        preference = d.preference;
        predicted = d.predicted;
        if (!decided_once) {
          open_loop_order = d.order;
          for (std::size_t i = 0; i < d.order.size() && i < d.order_predicted.size(); ++i)
            open_loop_predicted[d.order[i]] = d.order_predicted[i];
        }
        decided_once = true;
      }
      if (!settings.replan) {
        preference = open_loop_order;
        predicted = open_loop_predicted;
      }
      for (int object : now.objects)  // whatever the policy left out comes last
        if (!contains(preference, object)) preference.push_back(object);
      bool disturbed = false;
      for (int object : preference) {
        if (contains(tried, object) || !contains(now.objects, object)) continue;
        tried.push_back(object);
        WorldRemoval r = remove_in_world(scene, world, now, object, settings);
        if (const auto p = predicted.find(object); p != predicted.end()) r.attempt.predicted = p->second;
        step.attempts.push_back(r.attempt);
        for (int lost : r.lost)
          if (!contains(step.dropped, lost)) step.dropped.push_back(lost);
        now = std::move(r.next);
        if (r.removed) {
          step.removed = object;
          break;
        }
        if (r.changed) {
          disturbed = true;
          break;
        }
      }
      if (!disturbed) break;  // removed, or every choice failed untouched
    }
    count_events(before, now, step.removed, step);
    for (const auto& a : step.attempts) {
      if (!std::isfinite(a.cost)) continue;
      if (std::isfinite(a.predicted)) {
        ++run.predicted_attempts;
        run.prediction_error += std::abs(a.cost - a.predicted);
        run.prediction_bias += a.cost - a.predicted;
      }
      step.cost += a.cost;
      if (a.cost > 0) step.excess += is_volume_cost(settings.planner.cost) ? std::max(0.0, a.cost - 1) : a.cost;
    }
    std::vector<int> events = step.dropped;
    for (int o : step.fell) events.push_back(o);
    for (int o : step.tipped) events.push_back(o);
    std::sort(events.begin(), events.end());
    step.events = static_cast<int>(std::unique(events.begin(), events.end()) - events.begin());
    run.excess += step.excess;
    run.events += step.events;
    run.drops += static_cast<int>(step.dropped.size());
    run.perceived_truth += step.perceived_truth ? 1 : 0;
    run.planning_time += step.planning_time;
    run.simulations += step.simulations;
    run.reused += step.reused;
    const bool stuck = step.removed < 0 && step.dropped.empty();
    run.steps.push_back(step);
    if (on_step) on_step(run.steps.back());
    if (settings.interrupt && settings.interrupt->load()) {
      run.interrupted = true;
      run.message = "interrupted";
      break;
    }
    if (stuck) {
      run.left = now.objects;
      run.message = "no object could be taken out: every choice failed (" +
                    std::string(to_string(step.attempts.empty() ? OutcomeStatus::planning_failure
                                                                : step.attempts.back().status)) +
                    ")";
      break;
    }
  }
  run.emptied = now.objects.empty();
  if (!run.emptied && run.left.empty()) run.left = now.objects;
  run.wall_time = std::chrono::duration<double>(Clock::now() - start).count();
  return run;
}

}  // namespace sda
