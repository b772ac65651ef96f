// The tree as the branch-and-bound search (branch_and_bound.h) holds it while it runs: a node
// on its path, and a child of the node being expanded.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "common/search/job.h"
#include "coordinator/search/planner.h"

namespace sda {

// A node's place in the search's visiting order (SearchNode::visit_key).
using VisitKey = std::vector<std::pair<double, int>>;

// One node on the search path: the configuration before its children's removals.
struct SearchNode {
  Configuration configuration;
  double cost = 0;           // accumulated from the root
  std::vector<int> removed;  // objects taken out so far, in order
  std::vector<PlanStep> steps;
  bool under_reused = false;  // below a node whose outcome came from the cache
  // Its place in the search's visiting order: each step's cost and its object's rank among its
  // siblings. Cheapest child first, equal costs in object order, so a node is visited before
  // every node whose key is lexicographically greater (when neither is cut).
  VisitKey visit_key;
  // Speculation on a predicted child (PlannerSettings::predict_children): the removals, by
  // exact_key, whose outcomes this node assumes disturbed nothing. Empty for a node the search
  // reached and for any node speculated on from outcomes alone.
  std::vector<std::vector<double>> guesses;
};

// A child of the node being expanded: removing `active`, with its outcome once known.
struct SearchChild {
  int active = -1;
  std::int64_t job = -1;  // the simulation asked for it, or −1
  bool have = false;
  bool from_cache = false;
  bool speculative = false;  // its job was asked for ahead of the search
  Outcome outcome;
};

// The configuration's exact bits and the active object (−1: the node itself): jobs asked for
// ahead of the search are matched to the bit.
std::vector<double> exact_key(const Configuration& configuration, int active);

}  // namespace sda
