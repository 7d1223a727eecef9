#pragma once
// Synthetic pad traces whose truth is known, for the diagnosis tests: four pads whose pressure
// follows a fixed cycle shape, simulated seeds with packing offsets and AR(1) "DEM" noise, and
// recordings with a concealed mechanism, sensor noise, gain jitter between cycles, another time
// origin and a drive frequency off the nominal one.

#include "diagnosis/mechanism.h"
#include "diagnosis/trace_mechanisms.h"

#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace beltsim::diagnosis::testing {

struct SyntheticRig
{
  double frequency = 2.5;             // the simulation's drive [Hz]
  double recording_frequency = 2.495; // the rig's actual drive [Hz]
  double dt = 0.004;                  // sampling [s]
  int simulated_cycles = 12;          // as many as recorded: creep and drift share the time base
  int recorded_cycles = 12;
  double dem_noise = 60.0;    // sd of the AR(1) pressure fluctuation [Pa]
  double ar = 0.5;            // its lag-one correlation per sample
  double packing = 8.0;       // sd of a seed's constant offset per pad [Pa]
  double swing_packing = 0.0; // sd of a seed's relative scale of each pad's swing [-]
  double white = 20.0;        // sensor white noise [Pa]
  double gain_jitter = 0.01;  // sd of the gain from cycle to cycle
  double stroke = 0.012;
  std::vector<std::string> pads = {"left bottom", "left top", "right bottom", "right top"};

  // The noiseless pressure of pad p at phase phi (cycle fractions) [Pa]: its mean and its swing.
  static double level(int p)
  {
    const double levels[] = {900.0, 450.0, 860.0, 430.0};
    return levels[p];
  }
  static double swing(int p, double phi)
  {
    const double amplitude[] = {300.0, 160.0, 280.0, 150.0};
    const double w = 2.0 * std::numbers::pi * phi;
    return amplitude[p] * (std::sin(w) + 0.25 * std::sin(2.0 * w + 0.7 + p));
  }
  static double truth(int p, double phi) { return level(p) + swing(p, phi); }

  analysis::CycleClock simulation_clock() const { return {frequency, 0.0, 1.0 / frequency}; }
  // The recording's true clock: its first sample lies 0.3 cycles into a cycle.
  analysis::CycleClock recording_clock() const
  {
    return {recording_frequency, -0.3 / recording_frequency, 0.0};
  }

  // Truth plus AR(1) noise, sampled from t = 0 for `cycles` cycles of `clock`'s frequency; a
  // packing offsets each pad by offset_sd and scales its swing by swing_sd (standard normal
  // draws).
  PadTraces physical(std::mt19937_64& rng, const analysis::CycleClock& clock, int cycles,
                     double offset_sd, double swing_sd) const
  {
    std::normal_distribution<double> normal;
    PadTraces out;
    const int n = static_cast<int>(std::lround(cycles / clock.frequency / dt));
    for (int p = 0; p < static_cast<int>(pads.size()); ++p) {
      analysis::Series s{pads[p], {}, {}};
      const double offset = offset_sd * normal(rng);
      const double scale = 1.0 + (swing_sd > 0.0 ? swing_sd * normal(rng) : 0.0);
      double e = dem_noise * normal(rng);
      for (int i = 0; i < n; ++i) {
        const double t = i * dt;
        e = ar * e + std::sqrt(1.0 - ar * ar) * dem_noise * normal(rng);
        s.time.push_back(t);
        const double phi = clock.phase(t);
        s.value.push_back(level(p) + scale * swing(p, phi) + offset + e);
      }
      out.push_back(std::move(s));
    }
    return out;
  }

  std::vector<PadTraces> simulation(std::mt19937_64& rng, int seeds) const
  {
    std::vector<PadTraces> out;
    for (int k = 0; k < seeds; ++k)
      out.push_back(physical(rng, simulation_clock(), simulated_cycles, packing, swing_packing));
    return out;
  }

  // The noiseless recording, with which a concealed operator is set up.
  PadTraces clean_recording() const
  {
    std::mt19937_64 none(0);
    SyntheticRig quiet = *this;
    quiet.dem_noise = 0.0;
    return quiet.physical(none, recording_clock(), recorded_cycles, 0.0, 0.0);
  }

  // A recording: the physical traces, `effect` applied (may be empty), then gain jitter per
  // cycle and white sensor noise.  The noise comes from `rng` alone, so the same seed gives the
  // same noise with and without the effect.
  PadTraces recording(std::mt19937_64& rng, const std::function<PadTraces(PadTraces)>& effect) const
  {
    PadTraces r = physical(rng, recording_clock(), recorded_cycles, packing, swing_packing);
    if (effect)
      r = effect(std::move(r));
    std::normal_distribution<double> normal;
    const analysis::CycleClock clock = recording_clock();
    std::vector<double> gain(recorded_cycles + 2);
    for (double& g : gain)
      g = 1.0 + gain_jitter * normal(rng);
    for (analysis::Series& s : r)
      for (std::size_t i = 0; i < s.time.size(); ++i)
        s.value[i] = s.value[i] * gain[clock.cycle(s.time[i]) + 1] + white * normal(rng);
    return r;
  }

  // RMSE of a recording against the truth over all its samples [Pa].
  double rmse(const PadTraces& r) const
  {
    double sum = 0.0;
    std::size_t n = 0;
    const analysis::CycleClock clock = recording_clock();
    for (std::size_t p = 0; p < r.size(); ++p)
      for (std::size_t i = 0; i < r[p].time.size(); ++i, ++n)
        sum += std::pow(r[p].value[i] - truth(static_cast<int>(p), clock.phase(r[p].time[i])), 2);
    return std::sqrt(sum / n);
  }
};

} // namespace beltsim::diagnosis::testing
