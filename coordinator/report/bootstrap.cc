#include "coordinator/report/bootstrap.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace sda {

MeanInterval bootstrap_mean(const std::vector<double>& values, double level, int resamples, std::uint64_t seed) {
  MeanInterval m;
  m.n = static_cast<int>(values.size());
  if (values.empty() || resamples < 1) {
    m.mean = m.lo = m.hi = NAN;
    return m;
  }
  double sum = 0;
  for (double v : values) sum += v;
  m.mean = sum / m.n;
  std::mt19937_64 random(seed);
  std::uniform_int_distribution<std::size_t> pick(0, values.size() - 1);
  std::vector<double> means;
  means.reserve(static_cast<std::size_t>(resamples));
  for (int r = 0; r < resamples; ++r) {
    double s = 0;
    for (std::size_t i = 0; i < values.size(); ++i) s += values[pick(random)];
    means.push_back(s / m.n);
  }
  std::sort(means.begin(), means.end());
  const auto at = [&](double q) {
    const auto i = static_cast<std::size_t>(std::clamp(std::floor(q * resamples), 0.0, resamples - 1.0));
    return means[i];
  };
  m.lo = at((1 - level) / 2);
  m.hi = at(1 - (1 - level) / 2);
  return m;
}

}  // namespace sda
