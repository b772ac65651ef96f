// Numbers and text for the tables, CSV files and SVG plots the reports write.
#pragma once

#include <string>
#include <vector>

namespace sda {

struct MeanSd {
  double mean = 0, sd = 0;  // NaN for no values; sd is the sample standard deviation
};
MeanSd mean_sd(const std::vector<double>& values);
// The q-quantile, linearly interpolated (q 0.5: the median); NaN for no values.
double quantile(std::vector<double> values, double q);

// "1.234" with the decimals and suffix; "–" for NaN and infinity.
std::string fixed(double v, int decimals, const char* suffix = "");
// Empty for "no such value", so that spreadsheets read a gap, not text.
std::string csv_number(double v, int decimals);
std::string csv_field(const std::string& s);
std::string xml_escape(const std::string& s);

}  // namespace sda
