// Tests coordinator/search/pile_merge.h on plans made by hand: three piles, each with its two
// best orders, merged into the whole scene's best two by the merge rule Σ C_g + (G − 1)·u.
#include "coordinator/search/pile_merge.h"

#include <gtest/gtest.h>

namespace sda {
namespace {

Configuration objects(std::vector<int> indices) {
  Configuration c;
  c.objects = std::move(indices);
  c.poses.assign(c.objects.size(), Pose{});
  return c;
}

// The order `first`, `second` of a two-object pile: the first removal costs `cost` (c_w) and
// leaves `second`; the last object is not simulated.
RankedSequence two_object_order(int first, int second, double cost) {
  PlanStep remove_first;
  remove_first.object = first;
  remove_first.cost = cost;
  remove_first.outcome.child = objects({second});
  remove_first.outcome.costs.weighted_swept_volume = cost;
  PlanStep last;
  last.object = second;
  last.cost = 0;
  last.simulated = false;
  return {{first, second}, cost, {remove_first, last}};
}

Plan pile_plan(RankedSequence best, RankedSequence second) {
  Plan p;
  p.ranked = {std::move(best), std::move(second)};
  p.lower_bound = p.ranked[0].cost;
  return p;
}

TEST(PileMerge, ThreePilesGiveTheBestTwoCombinationsWithTheirJoins) {
  // Piles {0,1}, {2,3}, {4,5}. Their second orders cost 0.3, 0.05 and 0.9 more than their
  // best: the scene's best is every pile's best, its second swaps in pile {2,3}'s second.
  // Each pile's last object but the scene's last costs u = 1 (the other piles rest).
  const std::vector<Plan> plans = {pile_plan(two_object_order(0, 1, 1.5), two_object_order(1, 0, 1.8)),
                                   pile_plan(two_object_order(2, 3, 1.2), two_object_order(3, 2, 1.25)),
                                   pile_plan(two_object_order(4, 5, 1.0), two_object_order(5, 4, 1.9))};
  const std::vector<Configuration> roots = {objects({0, 1}), objects({2, 3}), objects({4, 5})};
  const Plan merged = merge_pile_plans(plans, roots, CostKind::weighted_swept_volume, 2);
  ASSERT_EQ(merged.ranked.size(), 2u);
  EXPECT_DOUBLE_EQ(merged.ranked[0].cost, 1.5 + 1.2 + 1.0 + 2 * 1.0);
  EXPECT_EQ(merged.ranked[0].order, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_DOUBLE_EQ(merged.ranked[1].cost, 1.5 + 1.25 + 1.0 + 2 * 1.0);
  // The least interleaving of 0 1 | 3 2 | 4 5: at each step the smallest next object.
  EXPECT_EQ(merged.ranked[1].order, (std::vector<int>{0, 1, 3, 2, 4, 5}));
  const std::vector<double> second_steps = {1.5, 1.0, 1.25, 1.0, 1.0, 0.0};
  ASSERT_EQ(merged.ranked[1].steps.size(), second_steps.size());
  for (std::size_t i = 0; i < second_steps.size(); ++i)
    EXPECT_DOUBLE_EQ(merged.ranked[1].steps[i].cost, second_steps[i]) << "step " << i;
  EXPECT_TRUE(merged.ranked[1].steps[1].last_of_pile);
  EXPECT_TRUE(merged.ranked[1].steps[3].last_of_pile);
  EXPECT_FALSE(merged.ranked[1].steps[5].last_of_pile);  // the scene's last: nothing left to rest
  EXPECT_EQ(merged.piles.size(), 3u);
}

}  // namespace
}  // namespace sda
