// Tests coordinator/report/text_format.h: the statistics and the escaping every table, CSV file
// and SVG plot of the reports relies on.
#include "coordinator/report/text_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace sda {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

TEST(TextFormat, MeanAndSampleStandardDeviation) {
  // 2, 4, 4, 4, 5, 5, 7, 9: mean 5, squared deviations sum to 32, sample variance 32 / 7.
  const MeanSd m = mean_sd({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_DOUBLE_EQ(m.mean, 5.0);
  EXPECT_DOUBLE_EQ(m.sd, std::sqrt(32.0 / 7.0));
  EXPECT_EQ(mean_sd({3.5}).sd, 0.0);  // one value: no spread
  EXPECT_TRUE(std::isnan(mean_sd({}).mean));
  EXPECT_TRUE(std::isnan(mean_sd({}).sd));
}

TEST(TextFormat, QuantilesInterpolateBetweenTheSortedValues) {
  EXPECT_DOUBLE_EQ(quantile({5, 1, 3}, 0.5), 3.0);     // the median of an odd count
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.5), 2.5);  // halfway between the middle two
  EXPECT_DOUBLE_EQ(quantile({10, 0}, 0.25), 2.5);      // a quarter of the way up
  EXPECT_DOUBLE_EQ(quantile({7, 1, 3}, 0.0), 1.0);     // the least
  EXPECT_DOUBLE_EQ(quantile({7, 1, 3}, 1.0), 7.0);     // the greatest
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
}

TEST(TextFormat, NumbersWithoutAValueReadAsADashInTablesAndAGapInCsv) {
  EXPECT_EQ(fixed(1.23456, 3), "1.235");
  EXPECT_EQ(fixed(2.5, 1, " s"), "2.5 s");
  EXPECT_EQ(fixed(kInfinity, 2), "–");
  EXPECT_EQ(fixed(NAN, 2), "–");
  EXPECT_EQ(csv_number(0.125, 2), "0.12");  // printf rounds the binary value: 0.125 is exact, to even
  EXPECT_EQ(csv_number(kInfinity, 2), "");
  EXPECT_EQ(csv_number(NAN, 2), "");
}

TEST(TextFormat, CsvFieldsAreQuotedOnlyWhenTheyMustBe) {
  EXPECT_EQ(csv_field("carton1"), "carton1");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("the \"left\" carton"), "\"the \"\"left\"\" carton\"");  // quotes doubled (RFC 4180)
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
}

TEST(TextFormat, XmlEscapingLeavesNoMarkupInText) {
  EXPECT_EQ(xml_escape("a < b & c > \"d\""), "a &lt; b &amp; c &gt; &quot;d&quot;");
  EXPECT_EQ(xml_escape("&amp;"), "&amp;amp;");  // escaped once more, not taken for an entity
  EXPECT_EQ(xml_escape("plain"), "plain");
}

}  // namespace
}  // namespace sda
