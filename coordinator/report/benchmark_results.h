// What sda benchmark writes: every policy's closed-loop runs on the same generated piles, as a
// table (markdown and CSV), one SVG plot of the damage per policy, and JSON.
#pragma once

#include <cmath>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace sda {

// One policy's closed-loop run on one pile.
struct BenchmarkRun {
  int pile = 0;
  std::string scene_file;
  int objects = 0;
  std::string policy;
  double excess = 0;  // realised excess damage: Σ (c_w − 1) over its steps
  int events = 0;     // objects dropped, fallen or tipped
  int drops = 0;      // objects lost from the workspace
  bool emptied = false;
  int left = 0;              // objects left when it got stuck
  int decisions = 0;         // steps
  double planning_time = 0;  // [s]
  std::int64_t simulations = 0, reused = 0;
  double wall_time = 0;  // [s]
  std::string error;     // a run that could not be made (the pile did not rest, …)
  // Its predictions against the world (Execution): attempts with one, Σ |realised − predicted|,
  // Σ (realised − predicted). runs.csv written before these were recorded reads 0.
  int predicted_attempts = 0;
  double prediction_error = 0, prediction_bias = 0;
  // Steps decided on the true poses, no noisy perception having come to rest
  // (ExecutedStep::perceived_truth). runs.csv written before it was recorded reads 0.
  int perceived_truth = 0;
};

// sda and its variants (sda-depthN, and --compare's "sda --flag …"): the search, which the table
// compares with the baselines.
bool is_search_policy(const std::string& policy);

// Per policy, in `policies` order.
struct PolicySummary {
  std::string policy;
  int piles = 0;
  double excess_mean = 0, excess_median = 0, excess_q25 = 0, excess_q75 = 0;
  double events_per_pile = 0, drops_per_pile = 0;
  double emptied_without_drop = 0;  // share of piles
  double emptied = 0;               // share of piles
  double planning_per_step = 0;     // [s]
  // Over every attempt with a prediction: mean |realised − predicted| and mean (realised −
  // predicted); NaN when none had one.
  double prediction_error = NAN, prediction_bias = NAN;
  double planning_per_pile = 0;  // [s]
  double perceived_truth = 0;    // share of its steps decided on the true poses
};

std::vector<PolicySummary> summarise(const std::vector<std::string>& policies, const std::vector<BenchmarkRun>& runs);
std::string benchmark_markdown(const std::vector<std::string>& policies, const std::vector<BenchmarkRun>& runs);
std::string benchmark_summary_csv(const std::vector<std::string>& policies, const std::vector<BenchmarkRun>& runs);
std::string benchmark_runs_csv(const std::vector<BenchmarkRun>& runs);
// The runs back from benchmark_runs_csv's text (a benchmark's runs.csv). Throws
// std::invalid_argument naming the line that cannot be read.
std::vector<BenchmarkRun> benchmark_runs_from_csv(const std::string& text);
// The runs of the piles every one of `policies` has run, in their order: an interrupted
// benchmark compares the policies on the same piles only.
std::vector<BenchmarkRun> complete_piles(const std::vector<std::string>& policies,
                                         const std::vector<BenchmarkRun>& runs);
// Excess damage per pile, per policy: quartile box, whiskers to the extremes, every pile a dot.
std::string damage_svg(const std::vector<std::string>& policies, const std::vector<BenchmarkRun>& runs);
std::string benchmark_json(const std::string& command, const std::vector<std::pair<std::string, std::string>>& settings,
                           const std::vector<std::string>& policies, const std::vector<BenchmarkRun>& runs);

}  // namespace sda
