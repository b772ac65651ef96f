#include "coordinator/search/search_record.h"

#include <utility>

namespace sda {

void SearchRecord::reached(std::vector<int> path, std::string outcome, double cost) {
  if (tree_.size() < max_tree_nodes_)
    tree_.push_back({std::move(path), std::move(outcome), cost});
  else
    ++left_out_;  // the report's picture of the tree is bounded; the search is not
}

void SearchRecord::pruned(bool under_reused, std::int64_t nodes, std::string_view reason) {
  if (nodes == 0) return;
  SearchStatistics& s = statistics_;
  std::int64_t& count = under_reused                   ? s.known_subtree
                        : reason == "bound"            ? s.bound
                        : reason == "active_moved"     ? s.active_moved
                        : reason == "out_of_workspace" ? s.out_of_workspace
                        : reason == "gripper_blocked"  ? s.gripper_blocked
                        : reason == "planning_failure" ? s.planning_failure
                        : reason == "horizon"          ? s.beyond_horizon
                                                       : s.other_failure;
  count = saturating_add(count, nodes);
}

}  // namespace sda
