#include "analysis/spectrum.h"

#include <cmath>
#include <complex>
#include <numbers>
#include <numeric>

namespace beltsim::analysis {

Spectrum amplitude_spectrum(const std::vector<double>& value, double dt)
{
  const std::size_t n = value.size();
  Spectrum s;
  if (n == 0)
    return s;
  const double mean = std::accumulate(value.begin(), value.end(), 0.0) / n;
  for (std::size_t k = 0; k <= n / 2; ++k) {
    // X_k = Σ x_j e^{-2πi jk/N}
    std::complex<double> x(0.0, 0.0);
    const double w = -2.0 * std::numbers::pi * k / n;
    for (std::size_t j = 0; j < n; ++j)
      x += (value[j] - mean) * std::polar(1.0, w * j);
    s.frequency.push_back(k / (n * dt));
    s.amplitude.push_back(2.0 * std::abs(x) / n);
  }
  return s;
}

double dominant_frequency(const std::vector<double>& value, double dt)
{
  if (value.size() < 4)
    return 0.0;
  const Spectrum s = amplitude_spectrum(value, dt);
  std::size_t best = 1;
  for (std::size_t k = 2; k < s.amplitude.size(); ++k)
    if (s.amplitude[k] > s.amplitude[best])
      best = k;
  return s.frequency[best];
}

} // namespace beltsim::analysis
