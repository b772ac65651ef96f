// How a job is sampled for robust planning (common/search/pose_sampling.h does the sampling).
#pragma once

#include <cstdint>
#include <string_view>

namespace sda {

enum class SampleStatistic {
  mean,      // arithmetic mean of the samples (infinite if any sample failed)
  quantile,  // the q-quantile by nearest rank: ⌈q·K⌉-th smallest (failures rank highest)
};

std::string_view to_string(SampleStatistic statistic);

struct PoseNoise {
  double position = 0;  // [m] standard deviation per axis
  double rotation = 0;  // [rad] standard deviation of the rotation angle, about a uniform axis
  bool any() const { return position > 0 || rotation > 0; }
};

struct SamplingSettings {
  int samples = 1;  // K: 1 is plain planning
  PoseNoise noise;
  std::uint64_t seed = 0;
  SampleStatistic statistic = SampleStatistic::mean;
  double quantile = 0.9;  // for SampleStatistic::quantile
};

}  // namespace sda
