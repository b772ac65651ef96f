// Table I of the paper: what happened to every node of the full removal-order tree.
#pragma once

#include <cstdint>
#include <limits>

namespace sda {

// Nodes of the full tree over n objects: Σ_{i=1..n} n!/i! (the root has n objects, a leaf one).
// From 21 objects on that exceeds int64: it saturates at kTreeSizeCap.
inline constexpr std::int64_t kTreeSizeCap = std::numeric_limits<std::int64_t>::max();
std::int64_t full_tree_size(int objects);
// Adds without passing int64's range: node counts of trees over 21+ objects saturate.
inline std::int64_t saturating_add(std::int64_t a, std::int64_t b) {
  return a > kTreeSizeCap - b ? kTreeSizeCap : a + b;
}

struct SearchStatistics {
  std::int64_t full_tree = 0;
  // Every node of the full tree is exactly one of these (nodes_accounted() == full_tree).
  std::int64_t root = 0;              // the perceived configuration, settled
  std::int64_t simulated = 0;         // its outcome came from a simulation run for it
  std::int64_t known_subtree = 0;     // reused from the similarity cache, or under such a node
  std::int64_t bound = 0;             // cost exceeds existing sequence
  std::int64_t active_moved = 0;      // under a node whose active object was pushed away
  std::int64_t out_of_workspace = 0;  // under a node where an object left the workspace
  std::int64_t planning_failure = 0;  // under a node with no reachable grasp
  std::int64_t gripper_blocked = 0;   // under a node where the gripper felt its force limit
  std::int64_t other_failure = 0;     // under a node that could not settle or diverged
  std::int64_t unexplored = 0;        // not reached: the search stopped before (gap, time, interrupt)
  std::int64_t by_piles = 0;          // interleavings of independent piles: their costs follow from the piles'
  std::int64_t beyond_horizon = 0;    // below a node at the lookahead depth (--depth): priced at the bound
  // For reference: simulated nodes the search kept (not failed, not cut by the bound) whose
  // cost is above the threshold.
  std::int64_t significant = 0;
  // Work done, including speculation for parallel simulators.
  std::int64_t simulations_run = 0;
  std::int64_t simulations_unnecessary = 0;  // run, but their outcome was never used
  std::int64_t cache_entries = 0;
  // A warm start: outcomes preloaded (distinct configurations), and how many the search reused.
  std::int64_t warm_start_entries = 0;
  std::int64_t warm_start_reused = 0;
  // Grasping, over the simulations the search used: how many ended with a grasp tried after one
  // or more blocked ones, how many candidates were given up, their wall time and all wall time.
  std::int64_t fallbacks = 0;
  std::int64_t grasps_given_up = 0;
  double given_up_wall_time = 0;    // [s]
  double simulation_wall_time = 0;  // [s]

  std::int64_t pruned() const {
    return known_subtree + bound + active_moved + out_of_workspace + planning_failure + gripper_blocked + other_failure;
  }
  std::int64_t nodes_accounted() const { return root + simulated + pruned() + unexplored + by_piles + beyond_horizon; }
};

}  // namespace sda
