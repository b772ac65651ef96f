// Closed-loop execution (sda execute): a world simulation holds the true state; at every step
// the robot perceives it with noise, lets the perception settle, asks its policy, and removes the
// policy's choice in the world. What the world did is the damage that counts
// (docs/benchmark.md#closed-loop-execution).
#pragma once

#include <cmath>

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/scene/scene.h"
#include "common/search/sampling_settings.h"
#include "common/search/simulator.h"
#include "coordinator/policy/policy.h"

namespace sda {

struct ExecutionSettings {
  PoseNoise perception_noise;  // added to the true poses at every perception
  std::uint64_t seed = 0;      // of the perception noise
  bool replan = true;          // false: the first decision's whole order, open-loop
  PlannerSettings planner;     // cost and weights of the realised costs, the engine of the world
  // Perceptions drawn again when one does not settle, before the true poses are used instead.
  int perception_draws = 5;
  // When set (SIGINT/SIGTERM), the run ends after the step under way: Execution::interrupted.
  const std::atomic<bool>* interrupt = nullptr;
};

struct Attempt {
  int object = -1;
  OutcomeStatus status = OutcomeStatus::ok;  // in the world
  std::string message;
  double cost = 0;  // realised, under the settings' cost; finite even when the status is not ok
  // What the policy predicted it would cost, on the perception it decided on; NaN where it did
  // not simulate it (the rules of thumb, a choice made after the pile changed under it).
  double predicted = NAN;
};

struct ExecutedStep {
  std::vector<Attempt> attempts;  // the last one removed the object, unless the run got stuck
  int removed = -1;               // the object taken out, or -1
  double cost = 0;                // Σ over the attempts' realised costs
  double excess = 0;              // Σ (cost − 1) over attempts that disturbed others (volume costs)
  std::vector<int> dropped;       // left the workspace: lost
  std::vector<int> fell;          // centre more than kFallHeight lower (common/search/events.h)
  std::vector<int> tipped;        // turned more than kTipAngle
  int events = 0;                 // objects dropped, fallen or tipped (each once)
  double planning_time = 0;       // [s]
  std::int64_t simulations = 0;   // the policy's
  std::int64_t reused = 0;        // outcomes reused from earlier decisions
  int perception_redraws = 0;     // perceptions that did not settle and were drawn again
  bool perceived_truth = false;   // no noisy perception settled: the true poses were used
};

struct Execution {
  std::vector<ExecutedStep> steps;
  bool emptied = false;       // every object was taken out or lost
  std::vector<int> left;      // objects left when no removal succeeded
  std::string message;        // why the run stopped early, or ""
  bool interrupted = false;   // stopped by ExecutionSettings::interrupt: not a whole run
  double excess = 0;          // Σ step excess: the realised excess damage
  int events = 0, drops = 0;  // Σ over steps; drops: objects lost
  int perceived_truth = 0;    // steps decided on the true poses (ExecutedStep::perceived_truth)
  double planning_time = 0;   // [s]
  std::int64_t simulations = 0, reused = 0;
  double wall_time = 0;  // [s]
  // The predictions against the world, over the attempts with a prediction and a finite
  // realised cost: how many, Σ |realised − predicted| and Σ (realised − predicted).
  int predicted_attempts = 0;
  double prediction_error = 0, prediction_bias = 0;
};

// Runs `policy` on the scene's settled perceived configuration as the true state, simulated by
// `world`. `on_step` (may be empty) hears each step as it ends.
Execution execute(const Scene& scene, const Configuration& truth, const Simulator& world, Policy& policy,
                  const ExecutionSettings& settings, const std::function<void(const ExecutedStep&)>& on_step = {});

}  // namespace sda
