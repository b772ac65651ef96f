// A base for test simulators that only define simulate(): settle() leaves every configuration
// as given, as a scene already at rest would be, and removed() starts an outcome in which the
// active object left and nothing else moved.
#pragma once

#include "common/search/simulator.h"

namespace sda {

class SettlesAsGiven : public Simulator {
 public:
  Outcome settle(const Configuration& configuration) const override {
    Outcome o;
    o.child = configuration;
    return o;
  }

 protected:
  // The job's outcome with the active object taken out and every other pose unchanged: ok, no
  // cost yet.
  static Outcome removed(const Job& job) {
    Outcome o;
    o.job_id = job.id;
    o.child = without(job.configuration, job.active);
    return o;
  }
};

}  // namespace sda
