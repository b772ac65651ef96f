// Tests coordinator/report/bootstrap.h against what sampling theory says of a mean.
#include "coordinator/report/bootstrap.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sda {
namespace {

TEST(Bootstrap, TheIntervalOfAMeanIsAboutTwoStandardErrorsWide) {
  // 100 values, half 0 and half 1: mean 0.5, standard error √(0.25 / 100) = 0.05, so a 95 %
  // interval of about 0.5 ± 1.96 · 0.05 = [0.40, 0.60].
  std::vector<double> values;
  for (int i = 0; i < 100; ++i) values.push_back(i % 2);
  const MeanInterval m = bootstrap_mean(values);
  EXPECT_DOUBLE_EQ(m.mean, 0.5);
  EXPECT_EQ(m.n, 100);
  EXPECT_NEAR(m.lo, 0.40, 0.02);
  EXPECT_NEAR(m.hi, 0.60, 0.02);
  // The same seed gives the same interval: a report repeats.
  const MeanInterval again = bootstrap_mean(values);
  EXPECT_EQ(again.lo, m.lo);
  EXPECT_EQ(again.hi, m.hi);
}

TEST(Bootstrap, EqualValuesHaveNoSpreadAndNoValuesHaveNoMean) {
  const MeanInterval same = bootstrap_mean({-1, -1, -1});
  EXPECT_EQ(same.mean, -1);
  EXPECT_EQ(same.lo, -1);
  EXPECT_EQ(same.hi, -1);
  const MeanInterval none = bootstrap_mean({});
  EXPECT_TRUE(std::isnan(none.mean) && std::isnan(none.lo) && std::isnan(none.hi));
}

}  // namespace
}  // namespace sda
