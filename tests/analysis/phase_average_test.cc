#include "analysis/phase_average.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace beltsim::analysis {
namespace {

TEST(PhaseAverage, RecoversACyclicSignalAndItsCycleToCycleBand)
{
  // p(t) = 1000 + 500 sin(2π f τ) + 100·(cycle index), f = 2.5 Hz, started at t = 1 s.
  const CycleClock clock{2.5, 1.0, 0.4};
  std::vector<double> t, p;
  for (int i = 0; i < 2000; ++i) {
    const double time = 1.0 + (i + 0.5) * 1e-3;
    t.push_back(time);
    p.push_back(1000.0 + 500.0 * std::sin(2.0 * std::numbers::pi * 2.5 * (time - 1.0)) +
                100.0 * clock.cycle(time));
  }
  const PhaseTrace trace = phase_average(t, p, clock, 20);
  ASSERT_EQ(trace.cycles, 4); // cycles 1..4; cycle 0 discarded
  for (int b = 0; b < 20; ++b) {
    // Bin mean of a sine over [b/20, (b+1)/20): sin at the centre × sinc(π/20).
    const double sine = 500.0 * std::sin(2.0 * std::numbers::pi * trace.phase[b]) *
                        std::sin(std::numbers::pi / 20) / (std::numbers::pi / 20);
    EXPECT_NEAR(trace.mean[b], 1000.0 + sine + 250.0, 0.05) << b;
    EXPECT_NEAR(trace.min[b], 1000.0 + sine + 100.0, 0.05);
    EXPECT_NEAR(trace.max[b], 1000.0 + sine + 400.0, 0.05);
  }
  // Window means: closed (phase 0.25) and open (0.75).
  EXPECT_NEAR(phase_window_mean(t, p, clock, 0.25, 0.05), 1250.0 + 500.0 * 0.9836, 2.0);
  EXPECT_NEAR(phase_window_mean(t, p, clock, 0.75, 0.05), 1250.0 - 500.0 * 0.9836, 2.0);
}

TEST(PhaseAverage, WindowWrapsAroundPhaseZero)
{
  EXPECT_TRUE(in_phase_window(0.98, 0.0, 0.05));
  EXPECT_TRUE(in_phase_window(0.02, 0.0, 0.05));
  EXPECT_FALSE(in_phase_window(0.06, 0.0, 0.05));
  EXPECT_FALSE(in_phase_window(0.5, 0.75, 0.05));
}

TEST(PhaseAverage, NoUsedSamplesGivesNaN)
{
  const CycleClock clock{2.5, 0.0, 10.0};
  EXPECT_TRUE(std::isnan(phase_window_mean({0.1, 0.2}, {1.0, 2.0}, clock, 0.25, 0.05)));
  EXPECT_EQ(phase_average({0.1, 0.2}, {1.0, 2.0}, clock, 4).cycles, 0);
}

} // namespace
} // namespace beltsim::analysis
