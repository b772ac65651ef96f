// Independent piles: groups of objects whose removals cannot reach one another, so that each
// group can be planned on its own (coordinator/search/pile_merge.h puts the plans together).
//
// Two objects share a pile when one is in the influence set of removing the other
// (local_simulator.h: the gripper's corridor, what lies within the margin, and the support
// below), on the root configuration, closed transitively. Removing objects only shortens a
// corridor (the approach starts clear of fewer objects), so a later configuration reaches no
// further. What the geometry cannot promise, a falling or rolling object travelling across,
// PileSimulator checks on every simulation.
#pragma once

#include <Eigen/Geometry>
#include <atomic>
#include <mutex>
#include <string>
#include <vector>

#include "common/scene/scene.h"
#include "common/search/simulator.h"
#include "worker/simulation/local_simulator.h"
#include "worker/simulation/simulation_settings.h"

namespace sda {

// The piles of `root`, each a list of object indices ascending, ordered by their first object.
std::vector<std::vector<int>> independent_piles(const Scene& scene, const Configuration& root,
                                                const SimulationSettings& settings, double margin);

// `configuration` restricted to `objects` (ascending indices), poses kept.
Configuration restricted(const Configuration& configuration, const std::vector<int>& objects);

// Simulates one pile's jobs with the other piles' objects left out of the simulation but in the
// job's context, so the gripper's path is the whole configuration's. Certifies every outcome:
// nothing that moved (beyond locality's rest tolerances) came within the margin of another
// pile, where it started or over the box from its start to its end. The first failure is kept,
// and independent() turns false: the piles' plans are then not the whole scene's.
class PileSimulator final : public Simulator {
 public:
  // `scene` and `inner` are borrowed. `others` holds every object of the other piles at rest.
  PileSimulator(const Scene& scene, const Simulator& inner, Configuration others, LocalitySettings locality = {});

  Outcome simulate(const Job& job) const override;
  Outcome settle(const Configuration& configuration) const override { return inner_.settle(configuration); }

  bool independent() const { return independent_; }
  std::string breach() const;  // why it is not, or ""

 private:
  const Scene& scene_;
  const Simulator& inner_;
  Configuration others_;
  std::vector<Eigen::AlignedBox3d> other_boxes_;  // their world boxes, by slot
  LocalitySettings locality_;
  mutable std::atomic<bool> independent_{true};
  mutable std::mutex breach_mutex_;
  mutable std::string breach_;
};

}  // namespace sda
