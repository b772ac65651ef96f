// Independent piles: groups of objects whose removals cannot reach one another, so that each
// group can be planned on its own (coordinator/search/pile_merge.h puts the plans together).
//
// Two objects share a pile when one is in the influence set of removing the other
// (local_simulator.h: the gripper's corridor, what lies within the margin, and the support
// below), on the root configuration, closed transitively. Removing objects only shortens a
// corridor (the approach starts clear of fewer objects), so a later configuration reaches no
// further. What the geometry cannot promise, a falling or rolling object travelling across,
// PileCertificate checks on every simulation: in process (PileSimulator) and on a farm
// (pile_dispatcher.h).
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

// The certificate of one pile's plan. Its jobs are simulated with the other piles' objects left
// out of the simulation but in the job's context, so the gripper's path is the whole
// configuration's; every outcome is checked: nothing that moved (beyond locality's rest
// tolerances) came within the margin of another pile, where it started or over the box from its
// start to its end, or for an object that fell out of the workspace, to where it left. The first
// failure is kept, and independent() turns false: the piles' plans are then not the whole
// scene's. Thread-safe.
class PileCertificate {
 public:
  // `scene` is borrowed. `others` holds every object of the other piles at rest.
  PileCertificate(const Scene& scene, Configuration others, LocalitySettings locality = {});

  Job in_context(const Job& job) const;  // `job` with the other piles added to its context
  void check(const Job& job, const Outcome& outcome) const;
  bool independent() const { return independent_; }
  std::string breach() const;  // why it is not, or ""

 private:
  void fail(const std::string& why) const;

  const Scene& scene_;
  Configuration others_;
  std::vector<Eigen::AlignedBox3d> other_boxes_;  // their world boxes, by slot
  LocalitySettings locality_;
  mutable std::atomic<bool> independent_{true};
  mutable std::mutex breach_mutex_;
  mutable std::string breach_;
};

// One pile's jobs on `inner` (borrowed), in the other piles' context and certified.
class PileSimulator final : public Simulator {
 public:
  PileSimulator(const Scene& scene, const Simulator& inner, Configuration others, LocalitySettings locality = {})
      : inner_(inner), certificate_(scene, std::move(others), locality) {}

  Outcome simulate(const Job& job) const override;
  Outcome settle(const Configuration& configuration) const override { return inner_.settle(configuration); }

  bool independent() const { return certificate_.independent(); }
  std::string breach() const { return certificate_.breach(); }

 private:
  const Simulator& inner_;
  PileCertificate certificate_;
};

}  // namespace sda
