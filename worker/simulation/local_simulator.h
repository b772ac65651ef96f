// Locality: a removal disturbs only what it can reach, so simulate only that, and prove it.
//
// The influence set of removing X from a configuration is
//   - every object the gripper paddle or the carried X passes within `margin` of, along the
//     grasp candidate's path up to the release (the corridor),
//   - every object within `margin` of X (what rests on it, leans on it or holds it),
//   - and, transitively, every object that holds one of those up from below (their support).
// The wrapped simulator runs the job with only X and that set; the objects left out go into
// the job's context, so the gripper's path is the one the whole configuration gives.
//
// Certificate: every simulated object that moved (more than `rest_distance` or `rest_angle`)
// stayed more than `margin` from every left-out object, both where it started (the boundary
// must rest) and over the box from its start to its end (a falling or rolling object must not
// reach one). Then nothing touched a left-out object, it did not move, and the step's costs,
// each a maximum over the passive objects (a resting object adds c_v = c_w = 1, c_p = c_l = 0),
// are those of the whole configuration up to the resting jitter the left-out objects would have
// had (micrometres; see docs/simulation.md). Otherwise the set grows by what was reached, and
// the objects within `margin` of the movers (and their support), and the job runs again: at
// most `max_widenings` times, then on the whole configuration.
//
// The local cache. A simulation's result depends only on what it was given: the simulated
// objects and their poses, the gripper's path and the cost weights. Those are its key, to the
// bit, so a removal whose neighbourhood is the same in another branch of the search (only
// far-away objects differ) is not simulated again: the stored outcome is exactly what the
// simulation would return, and the certificate is checked again against the new left-out objects.
// A budget-stopped outcome is not stored, and a stored one is reused for a budget only when its
// cost is within it (so the simulation would not have stopped early either).
#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "common/scene/scene.h"
#include "common/search/simulator.h"
#include "worker/simulation/simulation_settings.h"

namespace sda {

struct LocalitySettings {
  double margin = 0.02;                // [m] "within reach": bounding boxes closer than this
  double rest_distance = 2e-3;         // [m] a boundary object that moved more was disturbed
  double rest_angle = 0.02;            // [rad]
  int max_widenings = 4;               // then the whole configuration is simulated
  std::size_t cache_entries = 200000;  // outcomes kept by the local cache; 0 turns it off
};

// Whether an object that went from `from` to `to` moved no more than the rest tolerances.
inline bool stayed_at_rest(const Pose& from, const Pose& to, const LocalitySettings& locality) {
  return (to.position - from.position).norm() <= locality.rest_distance &&
         to.orientation.angularDistance(from.orientation) <= locality.rest_angle;
}

// Indices into Scene::objects of the influence set of removing `active` (not including it),
// ascending. `settings` gives the grasp candidates' paths.
std::vector<int> influence_set(const Scene& scene, const Configuration& configuration, int active,
                               const SimulationSettings& settings, double margin);

class LocalSimulator final : public Simulator {
 public:
  // Both references are borrowed and must outlive it. `simulation` must be the wrapped
  // simulator's settings: the grasp paths are planned with them.
  LocalSimulator(const Scene& scene, const Simulator& inner, SimulationSettings simulation,
                 LocalitySettings locality = {});

  Outcome simulate(const Job& job) const override;
  Outcome settle(const Configuration& configuration) const override { return inner_.settle(configuration); }

  struct Counters {
    std::int64_t jobs = 0;                   // simulated through this wrapper
    std::int64_t local = 0;                  // of which certified with fewer objects than the configuration
    std::int64_t widenings = 0;              // reruns with a wider set
    std::int64_t whole = 0;                  // of which fell back to the whole configuration
    std::int64_t objects = 0;                // Σ objects in the accepted simulations
    std::int64_t configuration_objects = 0;  // Σ objects in the jobs' configurations
    std::int64_t reused = 0;                 // simulations answered by the local cache
  };
  Counters counters() const;

 private:
  const Scene& scene_;
  const Simulator& inner_;
  SimulationSettings simulation_;
  LocalitySettings locality_;
  // The inner simulation of `run`, or its stored outcome. `path` is the grasp's fingerprint.
  Outcome simulate_cached(const Job& run, const std::vector<double>& path) const;

  mutable std::atomic<std::int64_t> jobs_{0}, local_{0}, widenings_{0}, whole_{0}, objects_{0},
      configuration_objects_{0}, reused_{0};
  mutable std::mutex cache_mutex_;
  mutable std::map<std::vector<double>, Outcome> cache_;
};

}  // namespace sda
