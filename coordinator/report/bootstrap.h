// A mean with its bootstrap confidence interval: for paired per-pile differences between two
// policies (sda benchmark), where a handful of piles cannot be assumed normal.
#pragma once

#include <cstdint>
#include <vector>

namespace sda {

struct MeanInterval {
  double mean = 0;
  double lo = 0, hi = 0;  // the percentile interval
  int n = 0;
};

// The mean of `values` and its percentile bootstrap interval at `level` (0.95: the 2.5th and
// 97.5th percentiles of `resamples` resampled means), seeded so that a report repeats. NaN
// throughout for no values.
MeanInterval bootstrap_mean(const std::vector<double>& values, double level = 0.95, int resamples = 10000,
                            std::uint64_t seed = 1);

}  // namespace sda
