// What the search met, for the report: the nodes it reached, in the order it did, up to a cap
// (the picture of the tree, Plan::tree), and every node it did not simulate, counted under the
// reason that cut it (SearchStatistics, the paper's Table I).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "coordinator/search/planner.h"
#include "coordinator/search/search_statistics.h"

namespace sda {

class SearchRecord {
 public:
  // `statistics` is borrowed.
  SearchRecord(std::size_t max_tree_nodes, SearchStatistics& statistics)
      : max_tree_nodes_(max_tree_nodes), statistics_(statistics) {}

  // A node reached: `path` from the root, what came of it, and its step's cost.
  void reached(std::vector<int> path, std::string outcome, double cost);
  // `nodes` nodes not simulated, cut for `reason` ("bound", "horizon" or a failure
  // status); under a node
  // whose outcome came from the cache they are counted as known.
  void pruned(bool under_reused, std::int64_t nodes, std::string_view reason);

  std::vector<TreeNode> take_tree() { return std::move(tree_); }
  std::int64_t left_out() const { return left_out_; }

 private:
  std::size_t max_tree_nodes_;
  SearchStatistics& statistics_;
  std::vector<TreeNode> tree_;
  std::int64_t left_out_ = 0;
};

}  // namespace sda
