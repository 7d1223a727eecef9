// The recording's clock: frequency from a sine fit, phase from the fundamental.

#include "diagnosis/alignment.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <random>

namespace beltsim::diagnosis {
namespace {

// p(t) = 500 + 200 sin(2 pi f (t - t0)) + 60 sin(4 pi f (t - t0)) + white noise (sd [Pa]).
analysis::Series trace(double f, double t0, double duration, unsigned seed, double sd)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sd);
  analysis::Series s{"pad", {}, {}};
  for (double t = 0.0; t < duration; t += 0.004) {
    const double w = 2.0 * std::numbers::pi * f * (t - t0);
    s.time.push_back(t);
    s.value.push_back(500.0 + 200.0 * std::sin(w) + 60.0 * std::sin(2.0 * w) + noise(rng));
  }
  return s;
}

TEST(FitDriveFrequency, RecoversAnOffNominalDriveExactlyWithoutNoise)
{
  const double f = fit_drive_frequency({trace(2.49, 0.1, 4.4, 1, 0.0)}, 2.5, 0.02);
  EXPECT_NEAR(f, 2.49, 1e-6);
}

TEST(FitDriveFrequency, RecoversAnOffNominalDriveWithinItsNoise)
{
  // 2.49 Hz against a nominal 2.5 Hz over 4.4 s, 1100 samples, noise 30 Pa on a 200 Pa sine:
  // the Cramer-Rao bound sqrt(12) sigma / (2 pi A sqrt(N) T) is 0.57 mHz; 4 of it is allowed.
  for (unsigned seed = 1; seed <= 3; ++seed)
    EXPECT_NEAR(fit_drive_frequency({trace(2.49, 0.1, 4.4, seed, 30.0)}, 2.5, 0.02), 2.49, 2.3e-3);
}

TEST(FundamentalPhase, IsTheDelayOfASine)
{
  // cos(2 pi (phase - 0.3)) has its fundamental at 0.3.
  analysis::Series s{"pad", {}, {}};
  for (double t = 0.0; t < 4.0; t += 0.001) {
    s.time.push_back(t);
    s.value.push_back(std::cos(2.0 * std::numbers::pi * (2.5 * t - 0.3)));
  }
  EXPECT_NEAR(fundamental_phase({s}, {2.5, 0.0, 0.0}), 0.3, 1e-3);
}

TEST(AlignRecording, BringsTheRecordingOntoTheSimulationsPhase)
{
  // Simulation: phase origin at t = 0.  Recording: the same trace, 0.137 s later in its own
  // time.  After alignment the recording's phase is the simulation's at equal shape: at the
  // middle of the recording (where a fit anchors it) within 0.005 cycles, five times the
  // phase noise of 30 Pa on 200 Pa over 1100 samples (sigma / (A sqrt(N/2)) / 2 pi).
  const analysis::CycleClock sim_clock{2.5, 0.0, 0.4};
  const PadTraces sim = {trace(2.5, 0.0, 4.4, 2, 30.0)};
  const PadTraces rec = {trace(2.5, 0.137, 4.4, 3, 30.0)};
  const analysis::CycleClock c = align_recording(rec, {sim}, sim_clock, 1, 0.02);
  EXPECT_NEAR(c.frequency, 2.5, 2.3e-3);
  const double t = 2.2, truth = 2.5 * (t - 0.137);
  double d = c.phase(t) - (truth - std::floor(truth));
  d -= std::round(d);
  EXPECT_NEAR(d, 0.0, 0.005);
  EXPECT_NEAR(c.discard, 1.0 / c.frequency, 1e-12);
}

} // namespace
} // namespace beltsim::diagnosis
