// What the planner asks of a simulator and what it gets back (docs/architecture.md):
// a Job in, an Outcome out. No simulator types appear here.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/costs/cost_kind.h"
#include "common/costs/costs.h"
#include "common/geometry/pose.h"
#include "common/search/engine_kind.h"
#include "common/search/sampling_settings.h"

namespace sda {

// The objects still in the scene and their (settled) poses.
struct Configuration {
  std::vector<int> objects;  // indices into Scene::objects, ascending
  std::vector<Pose> poses;   // poses[i] is the pose of objects[i]
};

// The configuration with `object` taken out, every other pose unchanged.
Configuration without(const Configuration& configuration, int object);
// Both configurations' objects together, ascending; they must not share an object.
Configuration merged(const Configuration& a, const Configuration& b);
// Appends every object index and pose to `key`, to the bit: keys for exact matches.
void append_exact(std::vector<double>& key, const Configuration& configuration);

// What a step that makes an object fall out of the workspace costs (docs/costs.md#drops).
enum class DropPolicy {
  infinite,  // the paper's: the order fails there (out_of_workspace)
  finite,    // the removal goes on; each fallen object costs its drop cost and leaves the pile
};
std::string_view to_string(DropPolicy policy);
std::optional<DropPolicy> parse_drop_policy(std::string_view name);

struct Job {
  std::int64_t id = 0;
  Configuration configuration;
  int active = -1;  // index into Scene::objects of the object to remove; must be in the configuration
  CostKind cost = CostKind::weighted_swept_volume;
  PoseWeights weights = kPaperPoseWeights;
  // A simulation whose running cost exceeds this may stop early (exceeds_budget).
  double budget = std::numeric_limits<double>::infinity();
  // The path's cost so far plus the bound on the rest: on a farm, budget = limit − offset for
  // the latest K-th best cost `limit`. live_budget (empty elsewhere) reads that while it runs.
  double budget_offset = 0;
  std::function<double()> live_budget;
  // Borrowed, may be null: once true, the simulation ends at its next check (simulation_failed),
  // so that a worker told to stop does not finish a long job first. Never on the wire.
  const std::atomic<bool>* abandon = nullptr;
  // False: no later bound may stop it. The planner reruns a node to the end this way when a
  // budget was passed by less than the rounding of its own cut test.
  bool live_bounds = true;
  bool record_trajectories = false;
  // The engine to simulate with: a simulator on another refuses the job (simulation_failed), so
  // that one plan never mixes engines.
  EngineKind engine = EngineKind::simbody;
  // The simulator may simulate only the objects the removal can reach, certified
  // (worker/simulation/local_simulator.h): how a farm's workers are asked for locality.
  bool local = false;
  // K > 1: simulate K copies, the first as given, the others with perturbed poses, and report
  // the statistic of their costs (SamplingSimulator).
  SamplingSettings sampling;
  DropPolicy drops = DropPolicy::infinite;
  std::int64_t priority = 0;  // dispatch hint, higher first: the search waits on deep nodes first
  // Objects left out of the simulation but not of the scene (locality): the grasp planner still
  // plans around them, so the gripper's path is the one the whole configuration gives.
  Configuration context;
};

// An expected result of the work, not an error: every status but ok and exceeds_budget makes
// the step's cost infinite.
enum class OutcomeStatus {
  ok,
  exceeds_budget,     // stopped early: costs are a proven lower bound above the budget
  active_moved,       // the active object was pushed out of reach before the grasp
  out_of_workspace,   // an object left the workspace
  planning_failure,   // no grasp candidate is reachable without the gripper hitting the environment
  unstable_start,     // the configuration does not rest: objects moved far while settling
  simulation_failed,  // the integrator gave up (diverged); reported, never a crash
  gripper_blocked,    // the contact force on the gripper passed the scene's gripper.force_limit
};

std::string_view to_string(OutcomeStatus status);
bool has_infinite_cost(OutcomeStatus status);

struct ObjectTrajectory {
  int object = -1;          // index into Scene::objects
  std::vector<Pose> poses;  // one per recording interval, from the start of the action
};

struct SimulationStats {
  double simulated_time = 0;      // [s]
  double wall_time = 0;           // [s]
  std::int64_t steps = 0;         // integrator steps
  int objects_simulated = 0;      // with locality, the objects in the last simulation run; else 0
  int local_runs = 0;             // with locality, simulations run for this job (1 + widenings); else 0
  double peak_gripper_force = 0;  // [N] the largest net contact force on the gripper at a sample
};

// A grasp candidate given up before the one an outcome reports: blocked on its approach.
struct GraspAttempt {
  std::string grasp;
  OutcomeStatus status = OutcomeStatus::gripper_blocked;
  std::string message;
  double wall_time = 0;  // [s]
};

// A passive object that fell out of the workspace during a removal with finite drops.
struct Drop {
  int object = -1;         // index into Scene::objects
  double fall_height = 0;  // [m] from where it started to the scene's drop floor
  double cost = 0;         // drop_cost(): at least 1
  Pose left_at;            // where it was when it left the workspace
};

struct Outcome {
  std::int64_t job_id = 0;
  OutcomeStatus status = OutcomeStatus::ok;
  Costs costs;                                 // over the passive objects; meaningful for ok and exceeds_budget
  Configuration child;                         // the passive objects' final poses: the next configuration
  std::vector<Drop> dropped;                   // passive objects that fell out, not in the child (ok only)
  std::string grasp;                           // the grasp candidate used: "access", "top", …
  std::vector<GraspAttempt> attempts;          // candidates given up before it, in the order tried
  double grasp_time = 0;                       // [s] from the start of the action: end of T1
  double release_time = 0;                     // [s] end of T2
  std::string message;                         // a human-readable reason for a non-ok status
  double record_interval = 0.01;               // [s]
  std::vector<ObjectTrajectory> trajectories;  // every object's, when the job asked for them
  std::vector<Pose> gripper_trajectory;        // likewise
  SimulationStats stats;
  std::string worker;  // on a farm: the worker that simulated it ("" in one process)
  // With both engines (sda plan --engine both): both verdicts where they disagree, else "".
  std::string engine_disagreement;

  // The cost the planner uses: infinite for failed steps; else the passive cost plus the drops'.
  double cost(CostKind kind) const;
  double drop_cost() const;  // Σ of dropped[i].cost
};

// Adds objects that stayed where they were to an outcome: to its child, and, when it has
// trajectories, as a constant trajectory each. Their resting cost is the caller's to add.
void add_resting_objects(Outcome& outcome, const Configuration& resting);

// A job whose simulation threw: simulation_failed with the reason, the passive objects where
// they started. A failed job is an answer like any other, never the end of a process.
Outcome failed_outcome(const Job& job, const std::string& why);

}  // namespace sda
