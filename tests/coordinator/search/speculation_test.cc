// Tests coordinator/search/speculation.h: the order it hands out nodes in, what it skips, and
// what it forgets.
#include "coordinator/search/speculation.h"

#include <gtest/gtest.h>

#include <limits>

#include "worker/synthetic/synthetic_simulator.h"

namespace sda {
namespace {

SearchNode node_at(std::vector<int> path, VisitKey key, int objects = 3) {
  SearchNode n;
  n.configuration = synthetic_configuration(objects);
  n.configuration.poses[0].position.x() += static_cast<double>(path.size()) + 0.1 * path.back();  // apart
  n.removed = std::move(path);
  n.visit_key = std::move(key);
  return n;
}

const Speculation::Cut kNothingCut = [](double) { return false; };
const Speculation::Open kAllOpen = [](const std::vector<int>&) { return true; };
const auto kForgetNothing = [](std::int64_t) {};

TEST(Speculation, HandsOutNodesInTheVisitingOrderOrByBoundEachOnce) {
  // Visiting order: cheapest step first, compared along the path from the root.
  Speculation visit(SpeculationOrder::visit, 100, std::nullopt);
  visit.propose(node_at({1}, {{1.5, 1}}), 5.0, kNothingCut, kAllOpen);
  visit.propose(node_at({0}, {{1.2, 0}}), 9.0, kNothingCut, kAllOpen);
  visit.propose(node_at({0, 2}, {{1.2, 0}, {1.0, 2}}), 7.0, kNothingCut, kAllOpen);
  std::vector<std::vector<int>> got;
  while (auto n = visit.next(kNothingCut, kAllOpen, kForgetNothing)) got.push_back(n->removed);
  EXPECT_EQ(got, (std::vector<std::vector<int>>{{0}, {0, 2}, {1}}));

  // By bound: the least cost so far plus bound first.
  Speculation bound(SpeculationOrder::bound, 100, std::nullopt);
  bound.propose(node_at({1}, {{1.5, 1}}), 5.0, kNothingCut, kAllOpen);
  bound.propose(node_at({0}, {{1.2, 0}}), 9.0, kNothingCut, kAllOpen);
  bound.propose(node_at({0, 2}, {{1.2, 0}, {1.0, 2}}), 7.0, kNothingCut, kAllOpen);
  got.clear();
  while (auto n = bound.next(kNothingCut, kAllOpen, kForgetNothing)) got.push_back(n->removed);
  EXPECT_EQ(got, (std::vector<std::vector<int>>{{1}, {0, 2}, {0}}));
}

TEST(Speculation, SkipsWhatIsCutLeftBehindOrBeingExpanded) {
  Speculation s(SpeculationOrder::visit, 100, std::nullopt);
  const SearchNode cut = node_at({0}, {{1.0, 0}});
  const SearchNode left = node_at({1}, {{1.1, 1}});
  const SearchNode expanding = node_at({2}, {{1.2, 2}});
  const SearchNode wanted = node_at({3}, {{1.3, 3}});
  s.propose(cut, 10.0, kNothingCut, kAllOpen);
  s.propose(left, 2.0, kNothingCut, kAllOpen);
  s.propose(expanding, 2.0, kNothingCut, kAllOpen);
  s.propose(wanted, 2.0, kNothingCut, kAllOpen);
  s.expanding(expanding.configuration, expanding.removed);
  const Speculation::Cut above_five = [](double value) { return value > 5; };
  const Speculation::Open not_one = [](const std::vector<int>& path) { return path != std::vector<int>{1}; };
  const auto n = s.next(above_five, not_one, kForgetNothing);
  ASSERT_TRUE(n);
  EXPECT_EQ(n->removed, std::vector<int>{3});
  EXPECT_FALSE(s.next(above_five, not_one, kForgetNothing));
}

TEST(Speculation, ARemovalSimilarToOneAskedBelowAnEarlierNodeIsSkipped) {
  Speculation s(SpeculationOrder::visit, 100, SimilarityTolerance{});
  Configuration c = synthetic_configuration(3);
  Configuration near = c;
  near.poses[1].position.x() += 0.001;  // 1 mm: within the 5 mm tolerance
  Configuration far = c;
  far.poses[1].position.x() += 0.02;
  const VisitKey early{{1.0, 0}}, late{{1.0, 1}}, earliest{{0.5, 2}};
  EXPECT_FALSE(s.similar_asked_before(c, 0, late));      // first of its kind: asked
  EXPECT_FALSE(s.similar_asked_before(far, 0, late));    // not similar: asked
  EXPECT_FALSE(s.similar_asked_before(near, 1, late));   // another active object: asked
  EXPECT_FALSE(s.similar_asked_before(near, 0, early));  // visited before the one asked: asked
  EXPECT_TRUE(s.similar_asked_before(near, 0, late));    // visited after it: its cache answers
  EXPECT_FALSE(s.similar_asked_before(near, 0, earliest));
  // Without a cache nothing answers a similar removal.
  Speculation no_cache(SpeculationOrder::visit, 100, std::nullopt);
  EXPECT_FALSE(no_cache.similar_asked_before(c, 0, early));
  EXPECT_FALSE(no_cache.similar_asked_before(near, 0, late));
}

TEST(Speculation, JobsBelowNodesTheSearchLeftAreForgottenAndHandedBack) {
  Speculation s(SpeculationOrder::visit, 2, std::nullopt);  // room for two speculated nodes
  for (int i = 0; i < 3; ++i) s.propose(node_at({i}, {{1.0, i}}), 1.0, kNothingCut, kAllOpen);
  s.asked(exact_key(synthetic_configuration(2), 5), 42, {0, 5});
  EXPECT_TRUE(s.asked_for(exact_key(synthetic_configuration(2), 5)));
  std::vector<std::int64_t> forgotten;
  const auto keep = [&](std::int64_t job) { forgotten.push_back(job); };
  EXPECT_TRUE(s.next(kNothingCut, kAllOpen, keep));
  EXPECT_TRUE(s.next(kNothingCut, kAllOpen, keep));
  // Full: making room forgets what the search has left (everything under node 0), and only that.
  const Speculation::Open not_under_zero = [](const std::vector<int>& path) { return path.front() != 0; };
  const auto third = s.next(kNothingCut, not_under_zero, keep);
  ASSERT_TRUE(third);
  EXPECT_EQ(third->removed, std::vector<int>{2});
  EXPECT_EQ(forgotten, std::vector<std::int64_t>{42});
  EXPECT_FALSE(s.asked_for(exact_key(synthetic_configuration(2), 5)));
  EXPECT_EQ(s.take(exact_key(synthetic_configuration(2), 5)), -1);
}

TEST(Speculation, NodesThatAssumedARefutedRemovalAreNotHandedOutAndPredictedOnesComeLast) {
  Speculation s(SpeculationOrder::visit, 10, std::nullopt);
  const std::vector<double> guess = exact_key(synthetic_configuration(3), 1);
  SearchNode assumed = node_at({1}, {{1.0, 1}});
  assumed.guesses = {guess};
  SearchNode also_assumed = node_at({1, 2}, {{1.0, 1}, {1.0, 2}});
  also_assumed.guesses = {exact_key(synthetic_configuration(3), 0), guess};
  SearchNode confirmed = node_at({0}, {{1.0, 0}});
  confirmed.guesses = {exact_key(synthetic_configuration(3), 0)};
  s.propose(assumed, 1.0, kNothingCut, kAllOpen);
  s.propose(also_assumed, 1.0, kNothingCut, kAllOpen);
  s.propose(confirmed, 1.0, kNothingCut, kAllOpen);
  s.propose(node_at({2}, {{1.1, 2}}), 1.0, kNothingCut, kAllOpen);
  s.refute(guess);
  std::vector<std::vector<int>> got;
  while (auto n = s.next(kNothingCut, kAllOpen, kForgetNothing)) got.push_back(n->removed);
  // The known node first, though it comes later in the visiting order: a predicted node only
  // takes a lane no known one wants.
  EXPECT_EQ(got, (std::vector<std::vector<int>>{{2}, {0}}));
}

TEST(Speculation, AJobsPlaceInTheTreeIsKeptUntilItsOutcomeArrives) {
  Speculation s(SpeculationOrder::visit, 10, std::nullopt);
  s.place(7, node_at({4}, {{1.0, 4}}), 2);
  EXPECT_FALSE(s.arrived(8));
  const auto placed = s.arrived(7);
  ASSERT_TRUE(placed);
  EXPECT_EQ(placed->first.removed, std::vector<int>{4});
  EXPECT_EQ(placed->second, 2);
  EXPECT_FALSE(s.arrived(7));
}

}  // namespace
}  // namespace sda
