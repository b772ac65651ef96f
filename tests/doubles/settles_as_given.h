// A base for test simulators that only define simulate(): settle() leaves every configuration
// as given, as a scene already at rest would be.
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
};

}  // namespace sda
