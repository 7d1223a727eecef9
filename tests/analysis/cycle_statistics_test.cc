#include "analysis/cycle_statistics.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace beltsim::analysis {
namespace {

TEST(CycleStatistics, PureSineGivesItsBinMeansWindowMeansAndFrequency)
{
  // p(t) = 2000 + 600 sin(2π f (t - 0.5)), f = 2 Hz, sampled at 1 kHz for 3 s from t = 0.5 s;
  // the first cycle is discarded, five cycles are used.
  const double f = 2.0, pi = std::numbers::pi;
  const CycleClock clock{f, 0.5, 0.5};
  Series s{"sine", {}, {}};
  for (int i = 0; i < 3000; ++i) {
    const double t = 0.5 + (i + 0.5) * 1e-3;
    s.time.push_back(t);
    s.value.push_back(2000.0 + 600.0 * std::sin(2.0 * pi * f * (t - 0.5)));
  }
  const CycleStatistics c = cycle_statistics(s, clock, {{0.25, 0.05}, {0.75, 0.05}}, 10, 1e-3);
  EXPECT_EQ(c.trace.cycles, 5);
  for (int b = 0; b < 10; ++b) {
    // Mean of a sine over a bin of width 1/10: its value at the centre × sinc(π/10); the mean of
    // a bin's 50 samples is that within 1e-5 of the amplitude.
    const double expected =
        2000.0 + 600.0 * std::sin(2.0 * pi * c.trace.phase[b]) * std::sin(pi / 10) / (pi / 10);
    EXPECT_NEAR(c.trace.mean[b], expected, 0.01) << b;
    EXPECT_NEAR(c.trace.min[b], c.trace.max[b], 1e-9) << b; // every cycle is the same
  }
  // Windows of half width 0.05 around the extremes: ± 600 sinc(0.1 π), from 50 samples each.
  const double window = 600.0 * std::sin(0.1 * pi) / (0.1 * pi);
  ASSERT_EQ(c.window_means.size(), 2u);
  EXPECT_NEAR(c.window_means[0], 2000.0 + window, 0.01);
  EXPECT_NEAR(c.window_means[1], 2000.0 - window, 0.01);
  EXPECT_DOUBLE_EQ(c.dominant_frequency, f); // 2.5 s used: f falls on bin 5
}

TEST(CycleStatistics, WindowWithoutSamplesIsNaN)
{
  const CycleClock clock{1.0, 0.0, 0.0};
  const CycleStatistics c =
      cycle_statistics({"s", {0.1, 0.2}, {1.0, 2.0}}, clock, {{0.7, 0.05}}, 4, 0.1);
  EXPECT_TRUE(std::isnan(c.window_means[0]));
  EXPECT_EQ(c.dominant_frequency, 0.0); // fewer than four samples
}

} // namespace
} // namespace beltsim::analysis
