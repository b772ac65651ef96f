// The one interface through which the planner and the farm see simulations.
#pragma once

#include "common/search/job.h"

namespace sda {

class Simulator {
 public:
  virtual ~Simulator() = default;
  // Removes job.active from job.configuration and reports what that did to the others.
  // Safe to call from several threads at once.
  virtual Outcome simulate(const Job& job) const = 0;
  // Lets a perceived configuration come to rest without a gripper; the outcome's child holds
  // every object's settled pose, or the status says why it cannot rest.
  virtual Outcome settle(const Configuration& configuration) const = 0;
};

}  // namespace sda
