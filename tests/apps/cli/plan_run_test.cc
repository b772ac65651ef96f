// Tests apps/cli/plan_run.h's plan_root with --piles on real Simbody: piles that a simulation
// shows to be joined are planned whole, and the note says why.
#include "apps/cli/plan_run.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "apps/cli/planner_flags.h"
#include "apps/cli/scene_arguments.h"

namespace sda::cli {
namespace {

using ::testing::AnyOf;
using ::testing::HasSubstr;

TEST(PlanRoot, PilesThatASimulationJoinsArePlannedWholeAndTheNoteSaysWhy) {
  // The cube is a pile of its own by the influence sets, but pulling the box lets the panel fall
  // onto it (IndependentPiles.ADisturbanceThatTravelsToAnotherPileBreaksTheCertificate):
  // the pile plans are thrown away, and the plan is the whole scene's.
  const std::string file = std::string(SDA_TEST_DATA_DIR) + "/panel_onto_cube.yaml";
  boost::program_options::options_description options;
  PlannerFlags flags;
  add_planner_flags(options, flags);
  // With finite drops the panel falls out of the workspace instead of stopping the step there:
  // its fall is not followed, so that too breaks the certificate, for its own reason.
  for (const std::string drops : {"infinite", "finite"}) {
    SCOPED_TRACE("--drops " + drops);
    const auto vm = parse_scene_arguments({file, "--piles", "--drops", drops}, options);
    const PlanRun run(file, vm, flags);
    ASSERT_TRUE(run.piles);
    const Outcome settled = run.settle_root();
    std::string note;
    const Plan plan = plan_root(run, settled.child, 2, {}, note);
    EXPECT_THAT(note, HasSubstr("piles: planned whole, since"));
    // With finite drops the panel, dragged towards the cube, may be seen within its reach before
    // it falls: either breaks the certificate, and the note names the one met first.
    if (drops == "infinite")
      EXPECT_THAT(note, HasSubstr("within reach of 'cube'"));
    else
      EXPECT_THAT(note,
                  AnyOf(HasSubstr("within reach of 'cube'"), HasSubstr("made 'panel' fall out of the workspace")));
    EXPECT_TRUE(plan.piles.empty()) << "planned by piles after all";
    ASSERT_FALSE(plan.ranked.empty());
    std::size_t fell = 0;
    for (const PlanStep& step : plan.ranked.front().steps) fell += step.outcome.dropped.size();
    EXPECT_EQ(plan.ranked.front().order.size() + fell, 3u);
  }
}

}  // namespace
}  // namespace sda::cli
