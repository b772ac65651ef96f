// A policy's whole removal order in simulation (sda plan --policy, and --replan never): decide on
// the configuration, remove its first choice that has a finite cost, decide again on what the
// simulation left, until one object is left. A choice the robot cannot carry out (no grasp, the
// gripper blocked, the object pushed away) gives way to the next; one that drops an object out of
// the workspace ends the order there, as it would end a robot's.
#pragma once

#include <string>

#include "coordinator/policy/policy.h"

namespace sda {

struct Rollout {
  RankedSequence sequence;  // cost infinite (and the steps so far) when every choice failed
  bool complete = false;
  std::string stopped;  // why not complete
  std::int64_t simulations = 0;
  double planning_time = 0;  // [s] the policy's, summed over its decisions
};

Rollout roll_out(Policy& policy, const Configuration& root, JobDispatcher& dispatcher, const PlannerSettings& settings);

}  // namespace sda
