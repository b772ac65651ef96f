#include "coordinator/search/speculation.h"

#include <algorithm>

namespace sda {

void Speculation::propose(SearchNode node, double value, const Cut& cut, const Open& open) {
  if (candidates_.size() >= kMaxCandidates) keep_useful_candidates(cut, open);
  if (candidates_.size() < kMaxCandidates)
    candidates_.push({value, std::move(node), order_ == SpeculationOrder::bound});
}

void Speculation::keep_useful_candidates(const Cut& cut, const Open& open) {
  std::priority_queue<Candidate> kept;
  for (; !candidates_.empty(); candidates_.pop())
    if (!cut(candidates_.top().value) && open(candidates_.top().node.removed) &&
        !refuted(candidates_.top().node.guesses))
      kept.push(candidates_.top());
  candidates_ = std::move(kept);
}

std::optional<SearchNode> Speculation::next(const Cut& cut, const Open& open,
                                            const std::function<void(std::int64_t)>& forgotten) {
  while (!candidates_.empty()) {
    Candidate top = candidates_.top();
    candidates_.pop();
    if (cut(top.value) || refuted(top.node.guesses)) continue;
    std::vector<double> key = exact_key(top.node.configuration, -1);
    if (speculated_nodes_.count(key) || !open(top.node.removed)) continue;
    if (speculated_nodes_.size() >= max_nodes_ || ++since_forgetting_ >= kForgetEvery) {
      forget_closed(open, forgotten);
      since_forgetting_ = 0;
      if (speculated_nodes_.size() >= max_nodes_) return std::nullopt;
    }
    speculated_nodes_[std::move(key)] = top.node.removed;
    return std::move(top.node);
  }
  return std::nullopt;
}

void Speculation::forget_closed(const Open& open, const std::function<void(std::int64_t)>& forgotten) {
  for (auto it = prefetched_.begin(); it != prefetched_.end();) {
    if (open(it->second.path)) {
      ++it;
      continue;
    }
    forgotten(it->second.job);
    it = prefetched_.erase(it);
  }
  for (auto it = speculated_nodes_.begin(); it != speculated_nodes_.end();)
    it = open(it->second) ? std::next(it) : speculated_nodes_.erase(it);
}

bool Speculation::similar_asked_before(const Configuration& configuration, int active, const VisitKey& visit_key) {
  if (!similar_) return false;
  if (asked_.size() >= kMaxAsked) asked_.clear();
  const VisitKey* earlier = asked_.find(configuration, active);
  if (earlier && *earlier < visit_key) return true;
  asked_.store(configuration, active, visit_key);  // the first of its kind, or visited before it
  return false;
}

void Speculation::asked(std::vector<double> key, std::int64_t job, std::vector<int> path) {
  prefetched_[std::move(key)] = {job, std::move(path)};
}

void Speculation::refute(std::vector<double> key) {
  if (refuted_.size() >= kMaxRefuted) refuted_.clear();  // refuted nodes may then be speculated on: waste, not error
  refuted_.insert(std::move(key));
}

bool Speculation::refuted(const std::vector<std::vector<double>>& guesses) const {
  return std::any_of(guesses.begin(), guesses.end(), [&](const auto& g) { return refuted_.count(g) > 0; });
}

std::int64_t Speculation::take(const std::vector<double>& key) {
  const auto it = prefetched_.find(key);
  if (it == prefetched_.end()) return -1;
  const std::int64_t job = it->second.job;
  prefetched_.erase(it);
  return job;
}

void Speculation::place(std::int64_t job, SearchNode parent, int active) {
  placed_.emplace(job, std::make_pair(std::move(parent), active));
}

std::optional<std::pair<SearchNode, int>> Speculation::arrived(std::int64_t job) {
  const auto it = placed_.find(job);
  if (it == placed_.end()) return std::nullopt;
  std::pair<SearchNode, int> p = std::move(it->second);
  placed_.erase(it);
  return p;
}

}  // namespace sda
