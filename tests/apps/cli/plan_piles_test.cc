// Tests apps/cli/plan_piles.h, the one decomposition by independent piles, with searches that
// only record what they are asked (no physics: which objects form a pile is geometry): each pile
// is searched with the other piles as its context, a failed certificate plans the whole scene
// and says why, and without --piles the whole scene is planned once.
#include "apps/cli/plan_piles.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "apps/cli/planner_flags.h"
#include "apps/cli/scene_arguments.h"
#include "apps/cli/usage_error.h"
#include "common/search/perceived_configuration.h"

namespace sda::cli {
namespace {

using ::testing::ElementsAre;

struct Asked {
  std::vector<std::vector<int>> roots, others;
  int whole = 0;
};

// Two stacks of two cartons 1 m apart (tests/data/two_stacks.yaml): objects 0, 1 and 2, 3.
Plan plan_two_stacks(const std::vector<std::string>& flags, Asked& asked, const std::string& breach_at_pile_2 = "") {
  const std::string file = std::string(SDA_TEST_DATA_DIR) + "/two_stacks.yaml";
  boost::program_options::options_description options;
  PlannerFlags planner_flags;
  add_planner_flags(options, planner_flags);
  std::vector<std::string> args{file};
  args.insert(args.end(), flags.begin(), flags.end());
  const PlanRun run(file, parse_scene_arguments(args, options), planner_flags);
  std::string note;
  const auto search_pile = [&](const Configuration& root, const Configuration& others, const PlannerSettings&, int pile,
                               std::string& breach) {
    asked.roots.push_back(root.objects);
    asked.others.push_back(others.objects);
    if (pile == 1) breach = breach_at_pile_2;
    return Plan{};
  };
  Plan plan = plan_by_piles(
      run, perceived_configuration(run.scene), search_pile,
      [&] {
        ++asked.whole;
        return Plan{};
      },
      note);
  EXPECT_EQ(note, breach_at_pile_2.empty() ? "" : "piles: planned whole, since " + breach_at_pile_2 + "\n");
  return plan;
}

TEST(PlanByPiles, EachPileIsSearchedWithTheOtherAsItsContextAndThePlansMerged) {
  Asked asked;
  const Plan plan = plan_two_stacks({"--piles"}, asked);
  EXPECT_THAT(asked.roots, ElementsAre(ElementsAre(0, 1), ElementsAre(2, 3)));
  EXPECT_THAT(asked.others, ElementsAre(ElementsAre(2, 3), ElementsAre(0, 1)));
  EXPECT_EQ(asked.whole, 0);
  EXPECT_THAT(plan.piles, ElementsAre(ElementsAre(0, 1), ElementsAre(2, 3)));
}

TEST(PlanByPiles, AFailedCertificatePlansTheWholeSceneAndTheNoteSaysWhy) {
  Asked asked;
  const Plan plan = plan_two_stacks({"--piles"}, asked, "removing 'b_bottom' moved 'b_top' within reach of 'a_top'");
  EXPECT_EQ(asked.roots.size(), 2u);
  EXPECT_EQ(asked.whole, 1);
  EXPECT_TRUE(plan.piles.empty());
}

TEST(PlanByPiles, WithoutPilesOrWithALookaheadTheWholeSceneIsPlannedOrRefused) {
  Asked asked;
  plan_two_stacks({}, asked);
  EXPECT_TRUE(asked.roots.empty());
  EXPECT_EQ(asked.whole, 1);
  Asked refused;
  EXPECT_THROW(plan_two_stacks({"--piles", "--depth", "2"}, refused), UsageError);
  EXPECT_TRUE(refused.roots.empty());
}

}  // namespace
}  // namespace sda::cli
