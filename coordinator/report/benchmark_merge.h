// Several benchmarks of the same piles in one table (sda benchmark --compare): a variant of the
// search run on its own (other planner flags, another farm) is compared pile by pile with the
// baselines another run made.
#pragma once

#include <string>
#include <vector>

#include "coordinator/report/benchmark_results.h"

namespace sda {

// One benchmark's folder: the flags it was started with (started-by.txt, one argument a line)
// and its runs (runs.csv).
struct BenchmarkFolder {
  std::string name;  // for messages and labels
  std::vector<std::string> started_by;
  std::vector<BenchmarkRun> runs;
};

struct MergedBenchmarks {
  std::vector<std::string> policies;  // the first folder's, then each later folder's search variants
  std::vector<BenchmarkRun> runs;
  std::vector<std::string> notes;  // baseline runs that two folders made differently
};

// The flags `folder` was started with that `first` was not, as one text ("--no-cache
// --samples 4"); a flag only `first` has reads "not --flag value". How many piles and where
// the output goes (--piles, --out, --policies, --resume, --summarise) are no difference.
std::string variant_label(const std::vector<std::string>& first, const std::vector<std::string>& folder);

// Every folder's search runs (sda, sda-depthN), a later folder's named "POLICY LABEL" by
// variant_label against the first ("POLICY FOLDER" where another folder has that name); each
// baseline's run of a pile from the first folder that has one. Throws std::invalid_argument
// when the folders did not run the same piles (the flags that make the piles and the
// perceptions differ, or a pile's object count does) or there are fewer than two.
MergedBenchmarks merge_benchmarks(const std::vector<BenchmarkFolder>& folders);

}  // namespace sda
