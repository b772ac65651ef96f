// Speculation: while simulators would idle, the search asks for the children of nodes it knows
// but has not reached (docs/scaling.md#speculation). This holds what speculation knows: the
// nodes it may expand, the jobs it asked for by exact removal, the nodes it expanded, and where
// each job sits in the tree until its outcome arrives. What is cut and what the search has left
// behind is the search's to say (branch_and_bound.cc); the plan never depends on speculation.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <queue>
#include <set>
#include <utility>
#include <vector>

#include "coordinator/search/planner.h"
#include "coordinator/search/search_node.h"
#include "coordinator/search/similarity_cache.h"

namespace sda {

class Speculation {
 public:
  // [nodes] speculated on at once: each holds up to k outcomes until the search gets there.
  // `tolerance`: the search's similarity cache's, or empty without one.
  Speculation(SpeculationOrder order, std::size_t max_nodes, std::optional<SimilarityTolerance> tolerance)
      : order_(order),
        max_nodes_(max_nodes),
        similar_(tolerance.has_value()),
        asked_(tolerance.value_or(SimilarityTolerance{})) {}

  using Cut = std::function<bool(double value)>;                   // a node worth `value` is cut
  using Open = std::function<bool(const std::vector<int>& path)>;  // the search has still to visit it

  // A node the search may expand, worth `value`: its cost so far plus the bound on the rest.
  void propose(SearchNode node, double value, const Cut& cut, const Open& open);
  // The next node to ask the children of: the first in the order that is neither cut nor left
  // behind, nor already asked. Now and then, and when full, forgets the jobs below nodes the
  // search has left, handing each to `forgotten`. Empty when there is none or no room.
  std::optional<SearchNode> next(const Cut& cut, const Open& open,
                                 const std::function<void(std::int64_t job)>& forgotten);

  // The search is expanding the node at `path` and asks for its children itself: speculation
  // need not (it asked for them again, on a lane the search's next request then waited for).
  void expanding(const Configuration& configuration, const std::vector<int>& path) {
    speculated_nodes_.emplace(exact_key(configuration, -1), path);
  }
  // Whether a removal similar to this one (within the cache's tolerance) was asked for below a
  // node that the search visits before the one at `visit_key`. Orders that reach nearly the same
  // configuration (a then b, b then a) abound, and the search, consuming in its order, takes the
  // earlier one's outcome from its cache when it gets to the later one: asking for this one too
  // would spend a simulator on nothing. Remembers this one otherwise.
  bool similar_asked_before(const Configuration& configuration, int active, const VisitKey& visit_key);
  // Speculation asked for `job`: the removal `key` (exact_key), whose outcome gives the node at `path`.
  void asked(std::vector<double> key, std::int64_t job, std::vector<int> path);
  // The removal `key` disturbed something (or failed): no node that assumed it did not
  // (SearchNode::guesses) is handed out. Jobs already asked below such a node are kept: the same
  // configuration, to the bit, is another order's real one (a then b, b then a).
  void refute(std::vector<double> key);
  bool asked_for(const std::vector<double>& key) const { return prefetched_.count(key) > 0; }
  // Hands the search the job asked for this removal, if any (−1).
  std::int64_t take(const std::vector<double>& key);

  // Where a job sits in the tree until its outcome arrives: its parent (without steps) and the
  // object it removes.
  void place(std::int64_t job, SearchNode parent, int active);
  std::optional<std::pair<SearchNode, int>> arrived(std::int64_t job);

 private:
  struct Candidate {
    double value = 0;  // cost so far + bound, for the cut
    SearchNode node;   // without steps
    bool by_bound = false;
    // priority_queue's top is the greatest: the node the search would visit first, or with
    // SpeculationOrder::bound the one whose completions may cost least (ties: visiting order).
    // A predicted node (SearchNode::guesses) only after every known one: it takes lanes that
    // would idle, not the ones a proof needs.
    bool operator<(const Candidate& o) const {
      if (node.guesses.empty() != o.node.guesses.empty()) return !node.guesses.empty();
      if (by_bound && value != o.value) return o.value < value;
      return o.node.visit_key < node.visit_key;
    }
  };
  struct Prefetched {
    std::int64_t job;
    std::vector<int> path;  // the node its outcome gives
  };
  bool refuted(const std::vector<std::vector<double>>& guesses) const;
  void keep_useful_candidates(const Cut& cut, const Open& open);
  void forget_closed(const Open& open, const std::function<void(std::int64_t)>& forgotten);

  static constexpr std::size_t kMaxCandidates = 20000;  // each holds a configuration
  static constexpr std::size_t kMaxAsked = 200000;      // removals remembered for similarity, then forgotten
  static constexpr std::size_t kMaxRefuted = 200000;    // refuted guesses remembered, then forgotten
  static constexpr int kForgetEvery = 64;               // speculated nodes between two clean-ups
  SpeculationOrder order_;
  std::size_t max_nodes_;
  int since_forgetting_ = 0;
  std::priority_queue<Candidate> candidates_;
  std::map<std::vector<double>, Prefetched> prefetched_;              // by exact removal
  std::map<std::vector<double>, std::vector<int>> speculated_nodes_;  // exact configuration → path
  std::map<std::int64_t, std::pair<SearchNode, int>> placed_;
  bool similar_;                           // the search has a similarity cache
  SimilarityMap<VisitKey> asked_;          // each removal asked for: the earliest node it was asked below
  std::set<std::vector<double>> refuted_;  // removals a predicted child was wrongly assumed of
};

}  // namespace sda
