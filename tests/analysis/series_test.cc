#include "analysis/series.h"

#include <gtest/gtest.h>

namespace beltsim::analysis {
namespace {

TEST(Series, IntervalMeansAreStampedAtTheirMidpoints)
{
  const Series s = at_interval_midpoints({"pad", {0.001, 0.002, 0.003}, {1.0, 2.0, 3.0}}, 0.001);
  EXPECT_EQ(s.name, "pad");
  EXPECT_DOUBLE_EQ(s.time[0], 0.0005);
  EXPECT_DOUBLE_EQ(s.time[2], 0.0025);
  EXPECT_EQ(s.value, (std::vector<double>{1.0, 2.0, 3.0}));
}

TEST(Series, MeanOfTwoSeriesCoversTheirCommonLength)
{
  const Series a{"left", {0.1, 0.2, 0.3}, {1.0, 2.0, 3.0}};
  const Series b{"right", {0.1, 0.2}, {3.0, 6.0}};
  const Series m = mean_of(a, b, "both");
  EXPECT_EQ(m.name, "both");
  EXPECT_EQ(m.time, (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(m.value, (std::vector<double>{2.0, 4.0}));
  EXPECT_EQ(mean_of(std::vector<double>{1.0, -1.0}, std::vector<double>{3.0, 1.0, 7.0}),
            (std::vector<double>{2.0, 0.0}));
}

} // namespace
} // namespace beltsim::analysis
