// Tests coordinator/report/benchmark_results.h: runs.csv read back, also as written by earlier versions,
// the share of steps decided on the truth, and the table's comparisons of every sda variant.
#include "coordinator/report/benchmark_results.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace sda {
namespace {

using ::testing::HasSubstr;

BenchmarkRun run(int pile, const std::string& policy, int events, int predicted, double error, double bias) {
  BenchmarkRun r;
  r.pile = pile;
  r.scene_file = "piles/pile_" + std::to_string(pile) + ".yaml";
  r.objects = 4;
  r.policy = policy;
  r.excess = 0.5 * events;
  r.events = events;
  r.emptied = true;
  r.decisions = 4;
  r.predicted_attempts = predicted;
  r.prediction_error = error;
  r.prediction_bias = bias;
  return r;
}

TEST(BenchmarkResults, RunsReadBackAsWrittenWithTheirPredictions) {
  const std::vector<BenchmarkRun> runs = {run(1, "sda", 2, 3, 0.75, -0.25), run(1, "greedy", 1, 3, 0.5, 0.5)};
  const auto back = benchmark_runs_from_csv(benchmark_runs_csv(runs));
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].policy, "sda");
  EXPECT_EQ(back[0].predicted_attempts, 3);
  EXPECT_DOUBLE_EQ(back[0].prediction_error, 0.75);
  EXPECT_DOUBLE_EQ(back[0].prediction_bias, -0.25);
  EXPECT_EQ(back[1].events, 1);
}

TEST(BenchmarkResults, StepsDecidedOnTheTruthReadBackAndShowAsAShareOfEveryStep) {
  std::vector<BenchmarkRun> runs = {run(1, "sda", 2, 3, 0.75, -0.25), run(2, "sda", 1, 3, 0.5, 0.5)};
  runs[0].perceived_truth = 3;  // of its 4 steps
  runs[1].perceived_truth = 0;
  const auto back = benchmark_runs_from_csv(benchmark_runs_csv(runs));
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].perceived_truth, 3);
  EXPECT_THAT(benchmark_markdown({"sda"}, back), HasSubstr("| 38 % |"));  // 3 of 8 steps
}

TEST(BenchmarkResults, RunsWrittenByEarlierVersionsStillRead) {
  const std::string header =
      "pile,scene_file,objects,policy,excess,events,drops,emptied,left,steps,planning_s,simulations,reused,wall_s,"
      "error";
  // Before the predictions were recorded (15 fields), and before the steps on the truth (18).
  const std::string oldest = header + "\n1,piles/pile_001.yaml,12,sda,9.9544,5,1,0,2,10,66.339,79,30,210.53,\n";
  const std::string older = header + ",predicted_attempts,prediction_error,prediction_bias\n" +
                            "1,piles/pile_001.yaml,12,sda,6.8608,5,1,0,4,8,34.376,212,27,115.39,,8,7.8072,-7.8072\n";
  for (const std::string& text : {oldest, older}) {
    const auto back = benchmark_runs_from_csv(text);
    ASSERT_EQ(back.size(), 1u);
    EXPECT_EQ(back[0].events, 5);
    EXPECT_EQ(back[0].perceived_truth, 0);
  }
  EXPECT_EQ(benchmark_runs_from_csv(oldest)[0].predicted_attempts, 0);
  EXPECT_EQ(benchmark_runs_from_csv(older)[0].predicted_attempts, 8);
  EXPECT_THROW(benchmark_runs_from_csv(oldest.substr(0, oldest.size() - 1) + ",1\n"),
               std::invalid_argument);  // 16 fields
}

TEST(BenchmarkResults, EverySearchVariantIsComparedWithGreedyAndTheMeanPredictionErrorIsShown) {
  std::vector<BenchmarkRun> runs;
  for (int pile = 1; pile <= 3; ++pile) {
    runs.push_back(run(pile, "sda", 1, 4, 2.0, 1.0));
    runs.push_back(run(pile, "sda-depth2", 0, 4, 1.0, -1.0));
    runs.push_back(run(pile, "greedy", 2, 4, 4.0, 4.0));
  }
  const std::string md = benchmark_markdown({"sda", "sda-depth2", "greedy"}, runs);
  EXPECT_THAT(md, HasSubstr("- sda against greedy: 1.00 against 2.00 events per pile (50 % fewer)"));
  EXPECT_THAT(md, HasSubstr("- sda-depth2 against greedy: 0.00 against 2.00 events per pile (100 % fewer)"));
  // Σ |error| / Σ attempts over its piles: 3 × 1.0 / 12, and the bias likewise.
  EXPECT_THAT(md, HasSubstr("| 0.250 (-0.250) |"));
  EXPECT_THAT(md, HasSubstr("| 1.000 (1.000) |"));  // greedy: 3 × 4.0 / 12
}

}  // namespace
}  // namespace sda
