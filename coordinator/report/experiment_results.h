// The paper's experiment (§VI): many plans of one scene from noisy perceptions, summarised as
// Table I (μ and σ over the runs, per scene and in total), the histogram of first-ranked
// sequences (Fig. 4) and a CSV of every run.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "coordinator/search/search_statistics.h"

namespace sda {

struct ExperimentRun {
  std::string scene;  // the scene's name
  int run = 0;        // 0-based
  unsigned long long seed = 0;
  bool planned = false;                            // false: did not settle, or no finite sequence
  std::string message;                             // why not
  std::vector<std::string> first, second;          // object names, first removed first; empty if none
  double first_cost = 0, second_cost = 0;          // Σ step costs; NaN when there is no such sequence
  double first_per_node = 0, second_per_node = 0;  // the paper's "mean costs per node"
  SearchStatistics statistics;
  double wall_time = 0;  // [s]
};

// "3-2-0-1": the paper's label of a sequence.
std::string sequence_label(const std::vector<std::string>& names);

// Table I in Markdown, one μ/σ column pair per scene (in `scenes` order) and the total.
std::string table1_markdown(const std::vector<std::string>& scenes, const std::vector<ExperimentRun>& runs);
// Fig. 4 for one scene: bars of how often each first-ranked sequence was chosen, most first.
std::string histogram_svg(const std::string& scene, const std::vector<ExperimentRun>& runs);
// Every run, one line each, with a header.
std::string runs_csv(const std::vector<ExperimentRun>& runs);
// The whole experiment as JSON: versions, the command, the settings (name → value), per-scene
// modal shares and every run.
std::string experiment_json(const std::string& command,
                            const std::vector<std::pair<std::string, std::string>>& settings,
                            const std::vector<std::string>& scenes, const std::vector<ExperimentRun>& runs);
// The versions that produced a result, one line: "sdafarm 0.1.0 (git abc123), Simbody 3.7, GNU 12.2.0".
std::string versions_line();
// How often the most frequent first-ranked sequence of `scene` was chosen, over its planned runs.
double modal_share(const std::string& scene, const std::vector<ExperimentRun>& runs);
// The most frequent first removal of `scene`'s planned runs and how often it was chosen: in
// closed loop only the first action is ever executed.
std::pair<std::string, double> first_action_share(const std::string& scene, const std::vector<ExperimentRun>& runs);

}  // namespace sda
