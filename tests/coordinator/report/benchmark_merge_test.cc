// Tests coordinator/report/benchmark_merge.h: benchmarks of the same piles in one table, each
// later folder's search runs named by its flags and paired with the first folder's baselines.
#include "coordinator/report/benchmark_merge.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

namespace sda {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

BenchmarkRun run(int pile, const std::string& policy, int events) {
  BenchmarkRun r;
  r.pile = pile;
  r.scene_file = "piles/pile_00" + std::to_string(pile) + ".yaml";
  r.objects = 5;
  r.policy = policy;
  r.excess = 0.5 * events;
  r.events = events;
  r.emptied = true;
  r.decisions = 5;
  return r;
}

const std::vector<std::string> kStudy = {"--piles", "2", "--objects", "5-6", "--seed", "1", "--time-limit", "4"};

std::vector<std::string> with(std::vector<std::string> flags, const std::vector<std::string>& more) {
  flags.insert(flags.end(), more.begin(), more.end());
  return flags;
}

TEST(BenchmarkMerge, AVariantIsNamedByItsFlagsAndPairedWithTheFirstFoldersGreedy) {
  const BenchmarkFolder a{"plain",
                          with(kStudy, {"--policies", "sda,greedy", "--out", "plain"}),
                          {run(1, "sda", 2), run(1, "greedy", 2), run(2, "sda", 1), run(2, "greedy", 3)}};
  const BenchmarkFolder b{"exact",
                          with(kStudy, {"--policies", "sda", "--no-cache", "--out", "exact"}),
                          {run(1, "sda", 1), run(2, "sda", 1)}};
  const MergedBenchmarks m = merge_benchmarks({a, b});
  EXPECT_THAT(m.policies, ElementsAre("sda", "greedy", "sda --no-cache"));
  ASSERT_EQ(m.runs.size(), 6u);
  EXPECT_TRUE(m.notes.empty());
  // Both variants against the one greedy: 1.5 and 1.0 events a pile against 2.5.
  const std::string table = benchmark_markdown(m.policies, m.runs);
  EXPECT_THAT(table, HasSubstr("- sda against greedy: 1.50 against 2.50"));
  EXPECT_THAT(table, HasSubstr("- sda --no-cache against greedy: 1.00 against 2.50"));
}

TEST(BenchmarkMerge, OnlyTheFlagsThatChangeWhatIsDecidedNameAVariant) {
  EXPECT_EQ(variant_label(with(kStudy, {"--event-cost", "2", "--out", "a"}),
                          with(kStudy, {"--event-cost", "10", "--set", "x=1", "--out", "b", "--resume"})),
            "--event-cost 10 --set x=1 not --event-cost 2");
  EXPECT_EQ(variant_label(with(kStudy, {"--no-cache"}), kStudy), "not --no-cache");
  EXPECT_EQ(variant_label(kStudy, with(kStudy, {"--policies", "sda-depth2", "--piles", "15"})), "");
}

TEST(BenchmarkMerge, AVariantWhoseNameAnotherFolderHasIsNamedByItsFolder) {
  const BenchmarkFolder a{"first", kStudy, {run(1, "sda", 1), run(1, "greedy", 1)}};
  const BenchmarkFolder again{"again", kStudy, {run(1, "sda", 2)}};
  const BenchmarkFolder b{"b", with(kStudy, {"--no-cache"}), {run(1, "sda", 0)}};
  const BenchmarkFolder c{"c", with(kStudy, {"--no-cache"}), {run(1, "sda", 3)}};
  const BenchmarkFolder deeper{"deeper", with(kStudy, {"--policies", "sda-depth2"}), {run(1, "sda-depth2", 1)}};
  EXPECT_THAT(merge_benchmarks({a, again, b, c, deeper}).policies,
              ElementsAre("sda", "greedy", "sda again", "sda --no-cache", "sda c", "sda-depth2"));
}

TEST(BenchmarkMerge, FoldersOfOtherPilesOrPerceptionsAreRefusedByName) {
  const BenchmarkFolder a{"a", kStudy, {run(1, "sda", 1)}};
  const BenchmarkFolder seed2{"seed2", {"--piles", "2", "--objects", "5-6", "--seed", "2"}, {run(1, "sda", 1)}};
  try {
    merge_benchmarks({a, seed2});
    FAIL() << "other piles were merged";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("seed2 was started with --seed 2, a with 1"));
  }
  const BenchmarkFolder quiet{"quiet", with(kStudy, {"--perception-noise", "0,0"}), {run(1, "sda", 1)}};
  EXPECT_THROW(merge_benchmarks({a, quiet}), std::invalid_argument);
  BenchmarkRun bigger = run(1, "sda", 1);
  bigger.objects = 6;
  const BenchmarkFolder other{"other", kStudy, {bigger}};
  EXPECT_THROW(merge_benchmarks({a, other}), std::invalid_argument);
  EXPECT_THROW(merge_benchmarks({a}), std::invalid_argument);
}

TEST(BenchmarkMerge, ABaselineRunTwiceDifferentlyIsNotedAndTheFirstKept) {
  const BenchmarkFolder a{"a", kStudy, {run(1, "greedy", 2), run(1, "sda", 2)}};
  const BenchmarkFolder b{"b", with(kStudy, {"--no-cache"}), {run(1, "greedy", 3), run(1, "sda", 1)}};
  const MergedBenchmarks m = merge_benchmarks({a, b});
  ASSERT_EQ(m.notes.size(), 1u);
  EXPECT_THAT(m.notes[0], HasSubstr("b's greedy run of pile 1 differs from the one kept (events 3 against 2)"));
  std::vector<int> greedy_events;
  for (const auto& r : m.runs)
    if (r.policy == "greedy") greedy_events.push_back(r.events);
  EXPECT_THAT(greedy_events, ElementsAre(2));
}

}  // namespace
}  // namespace sda
