#include "diagnosis/alignment.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace beltsim::diagnosis {
namespace {

// Harmonics fitted with the fundamental: a pad trace is far from a sine, and the leakage of an
// unfitted second harmonic shifts the fundamental's peak by about 1/(10 T).
constexpr int fitted_harmonics = 3;
constexpr int n_coefficients = 2 * fitted_harmonics + 1;

// Variance explained by the harmonics of f, summed over pads.
double sine_power(const PadTraces& pads, double f)
{
  using Vector = Eigen::Matrix<double, n_coefficients, 1>;
  using Matrix = Eigen::Matrix<double, n_coefficients, n_coefficients>;
  double power = 0.0;
  for (const analysis::Series& s : pads) {
    Matrix a = Matrix::Zero();
    Vector rhs = Vector::Zero();
    for (std::size_t i = 0; i < s.time.size(); ++i) {
      const double w = 2.0 * std::numbers::pi * f * s.time[i];
      Vector x;
      x(0) = 1.0;
      for (int h = 1; h <= fitted_harmonics; ++h) {
        x(2 * h - 1) = std::cos(h * w);
        x(2 * h) = std::sin(h * w);
      }
      a += x * x.transpose();
      rhs += x * s.value[i];
    }
    const Vector c = a.ldlt().solve(rhs);
    // The fitted harmonics' share of the sum of squares: c' A c minus the mean's part.
    power += c.dot(a * c) - rhs(0) * rhs(0) / a(0, 0);
  }
  return power;
}

} // namespace

double fit_drive_frequency(const PadTraces& pads, double nominal, double relative_range)
{
  // A grid fine enough to land in the main lobe (width ~ 1/T), then golden-section search.
  constexpr int grid = 400;
  const double lo = nominal * (1.0 - relative_range), hi = nominal * (1.0 + relative_range);
  const double h = (hi - lo) / grid;
  double best = lo, best_power = -1.0;
  for (int k = 0; k <= grid; ++k) {
    const double f = lo + k * h, p = sine_power(pads, f);
    if (p > best_power) {
      best_power = p;
      best = f;
    }
  }
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = best - h, b = best + h;
  double c = b - g * (b - a), d = a + g * (b - a);
  double pc = sine_power(pads, c), pd = sine_power(pads, d);
  while (b - a > 1e-7 * nominal) {
    if (pc > pd) {
      b = d, d = c, pd = pc;
      c = b - g * (b - a), pc = sine_power(pads, c);
    } else {
      a = c, c = d, pc = pd;
      d = a + g * (b - a), pd = sine_power(pads, d);
    }
  }
  return 0.5 * (a + b);
}

double fundamental_phase(const PadTraces& pads, const analysis::CycleClock& clock)
{
  // From the samples themselves, mean removed: bin centres would misplace the phase by up to
  // half a sample spacing, differently for two differently sampled traces.
  std::complex<double> c = 0.0;
  for (const analysis::Series& s : pads) {
    double mean = 0.0, n = 0.0;
    for (std::size_t i = 0; i < s.time.size(); ++i)
      if (clock.used(s.time[i]))
        mean += s.value[i], n += 1.0;
    mean /= std::max(n, 1.0);
    for (std::size_t i = 0; i < s.time.size(); ++i)
      if (clock.used(s.time[i]))
        c +=
            (s.value[i] - mean) * std::polar(1.0, -2.0 * std::numbers::pi * clock.phase(s.time[i]));
  }
  // A trace cos(2 pi (phase - d)) has c proportional to exp(-2 pi i d).
  const double d = -std::arg(c) / (2.0 * std::numbers::pi);
  return d - std::floor(d);
}

analysis::CycleClock align_recording(const PadTraces& recording,
                                     const std::vector<PadTraces>& seeds,
                                     const analysis::CycleClock& simulation_clock,
                                     int discarded_cycles, double relative_range)
{
  if (recording.empty() || recording.front().time.empty())
    throw std::invalid_argument("align_recording: an empty recording");
  const double f = fit_drive_frequency(recording, simulation_clock.frequency, relative_range);
  analysis::CycleClock clock{f, recording.front().time.front(), 0.0};
  double sim_phase = 0.0;
  {
    // The mean over seeds of the fundamental, as a unit vector per seed.
    std::complex<double> c = 0.0;
    for (const PadTraces& s : seeds)
      c += std::polar(1.0, 2.0 * std::numbers::pi * fundamental_phase(s, simulation_clock));
    sim_phase = std::arg(c) / (2.0 * std::numbers::pi);
  }
  // Recording phase phi' = phi - shift puts its fundamental where the simulation's is.
  double shift = fundamental_phase(recording, clock) - sim_phase;
  shift -= std::floor(shift);
  clock.t_start += shift / f;
  clock.discard = discarded_cycles / f;
  return clock;
}

} // namespace beltsim::diagnosis
