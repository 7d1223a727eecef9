#include "rig/rig_results.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace beltsim::rig {
namespace {

// Pads that read mean + amplitude sin(2π f (t - t_start)), sampled as interval means stamped at
// the end of each 1 ms interval, with f = 2.5 Hz from t = 1 s; the first cycle is discarded.
RigRecording synthetic_recording()
{
  RigRecording r;
  r.sample_interval = 1e-3;
  r.clock = {2.5, 1.0, 0.4};
  r.closed = {0.25, 0.05};
  r.open = {0.75, 0.05};
  r.loaded_length = 0.13;
  const std::pair<const char*, double> pads[] = {
      {"left bottom", 1000.0}, {"left top", 400.0}, {"right bottom", 3000.0}, {"right top", 800.0}};
  for (const auto& [name, mean] : pads) {
    analysis::Series s{name, {}, {}};
    for (int i = 0; i < 4400; ++i) {
      const double t_mid = 1.0 + (i + 0.5) * 1e-3;
      s.time.push_back(t_mid + 0.5e-3);
      s.value.push_back(mean + 0.5 * mean * std::sin(2.0 * std::numbers::pi * 2.5 * (t_mid - 1.0)));
    }
    r.pads.push_back(s);
  }
  for (int b = 0; b < 19; ++b) {
    r.profiles.distance.push_back(0.005 + 0.01 * b);
    r.profiles.left_closed.push_back(100.0 * b);
    r.profiles.right_closed.push_back(300.0 * b);
    r.profiles.left_open.push_back(50.0);
    r.profiles.right_open.push_back(b == 3 ? 250.0 : 150.0);
  }
  return r;
}

TEST(RigResults, ReducesEachPadAndTheMeanOfBothSides)
{
  const RigResults results = analyse_rig(synthetic_recording());
  ASSERT_EQ(results.pads.size(), 6u);
  const char* names[] = {"left bottom", "left top", "right bottom", "right top", "bottom", "top"};
  const double means[] = {1000.0, 400.0, 3000.0, 800.0, 2000.0, 600.0};
  // Window means of half width 0.05 around the extremes: mean ± amplitude sinc(0.1 π); the 40
  // samples of a window give that within 1e-5 of the amplitude.
  const double sinc = std::sin(0.1 * std::numbers::pi) / (0.1 * std::numbers::pi);
  for (int k = 0; k < 6; ++k) {
    const PadResult& p = results.pads[k];
    EXPECT_EQ(p.name, names[k]);
    EXPECT_NEAR(p.time.front(), 1.0005, 1e-12); // stamped at the interval mid-points
    EXPECT_NEAR(p.closed_mean, means[k] * (1.0 + 0.5 * sinc), 1e-5 * means[k]) << p.name;
    EXPECT_NEAR(p.open_mean, means[k] * (1.0 - 0.5 * sinc), 1e-5 * means[k]) << p.name;
    EXPECT_DOUBLE_EQ(p.dominant_frequency, 2.5) << p.name;
    EXPECT_EQ(p.trace.cycles, 10);
  }
  EXPECT_EQ(results.cycles_used, 10);
}

TEST(RigResults, SummarisesTheTwoSideProfilesWithinTheLoadedLength)
{
  const RigResults results = analyse_rig(synthetic_recording());
  const ProfileResult& p = results.profile;
  ASSERT_EQ(p.closed.size(), 19u);
  EXPECT_DOUBLE_EQ(p.closed[4], 800.0);
  EXPECT_DOUBLE_EQ(p.open[3], 150.0);
  // Closed: 200 b rises to the last bin within L = 0.13 m (b = 12, centre 0.125 m).
  EXPECT_DOUBLE_EQ(p.closed_summary.max_pressure, 2400.0);
  EXPECT_DOUBLE_EQ(p.closed_summary.peak_distance, 0.125);
  EXPECT_DOUBLE_EQ(p.closed_summary.mean_pressure, 1200.0);
  EXPECT_DOUBLE_EQ(p.open_summary.max_pressure, 150.0);
  EXPECT_DOUBLE_EQ(p.open_summary.peak_distance, 0.035);
  EXPECT_DOUBLE_EQ(p.left_closed[2], 200.0); // the sides are kept as recorded
}

} // namespace
} // namespace beltsim::rig
