// The Simbody simulator: one manipulation (paper Alg. 2) or one settling per call, each in a
// system of its own, so calls may run in parallel threads and are bit-for-bit repeatable.
#pragma once

#include <memory>

#include "common/scene/scene.h"
#include "common/search/simulator.h"
#include "worker/simulation/simulation_settings.h"

namespace sda {

class SimbodySimulator final : public Simulator {
 public:
  // `scene` is borrowed and must outlive the simulator.
  explicit SimbodySimulator(const Scene& scene, SimulationSettings settings = {});
  ~SimbodySimulator() override;
  SimbodySimulator(const SimbodySimulator&) = delete;
  SimbodySimulator& operator=(const SimbodySimulator&) = delete;

  Outcome simulate(const Job& job) const override;
  Outcome settle(const Configuration& configuration) const override;

  const SimulationSettings& settings() const { return settings_; }

 private:
  Outcome simulate_unguarded(const Job& job) const;
  struct Generators;
  const Scene* scene_;
  SimulationSettings settings_;
  std::unique_ptr<Generators> generators_;  // one swept-volume generator per scene object
};

}  // namespace sda
