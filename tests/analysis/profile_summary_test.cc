#include "analysis/profile_summary.h"

#include <gtest/gtest.h>

namespace beltsim::analysis {
namespace {

TEST(ProfileSummary, ReadsMaximumMeanAndPeakWithinTheLoadedLength)
{
  std::vector<double> centres, p;
  for (int b = 0; b < 19; ++b) {
    centres.push_back(0.005 + 0.01 * b);
    p.push_back(b < 13 ? 100.0 * (b + 1) * (13 - b) : 9999.0); // beyond L: ignored
  }
  const ProfileSummary s = summarise_profile(centres, p, 0.13);
  EXPECT_DOUBLE_EQ(s.max_pressure, 100.0 * 7 * 7);
  EXPECT_DOUBLE_EQ(s.peak_distance, 0.065);
  EXPECT_DOUBLE_EQ(s.peak_fraction, 0.5);
  double sum = 0.0;
  for (int b = 0; b < 13; ++b)
    sum += p[b];
  EXPECT_DOUBLE_EQ(s.mean_pressure, sum / 13);
  EXPECT_THROW(summarise_profile(centres, p, 0.001), std::invalid_argument);
}

} // namespace
} // namespace beltsim::analysis
