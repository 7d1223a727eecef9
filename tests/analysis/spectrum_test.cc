#include "analysis/spectrum.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <random>

namespace beltsim::analysis {
namespace {

TEST(Spectrum, FindsTheAmplitudeAndFrequencyOfASine)
{
  // 1.2 s at 1 kHz: 2.5 Hz falls on bin 3, 7.5 Hz on bin 9.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 50.0);
  std::vector<double> x;
  for (int i = 0; i < 1200; ++i) {
    const double t = i * 1e-3;
    x.push_back(800.0 + 400.0 * std::sin(2.0 * std::numbers::pi * 2.5 * t) +
                150.0 * std::cos(2.0 * std::numbers::pi * 7.5 * t) + noise(rng));
  }
  const Spectrum s = amplitude_spectrum(x, 1e-3);
  EXPECT_NEAR(s.frequency[3], 2.5, 1e-12);
  EXPECT_NEAR(s.amplitude[3], 400.0, 10.0);
  EXPECT_NEAR(s.amplitude[9], 150.0, 10.0);
  EXPECT_NEAR(s.amplitude[0], 0.0, 1e-9); // mean removed
  EXPECT_DOUBLE_EQ(dominant_frequency(x, 1e-3), 2.5);
}

TEST(Spectrum, DominantFrequencyNeedsSamples)
{
  EXPECT_EQ(dominant_frequency({1.0, 2.0}, 1e-3), 0.0);
}

} // namespace
} // namespace beltsim::analysis
