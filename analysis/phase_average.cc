#include "analysis/phase_average.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace beltsim::analysis {

double CycleClock::phase(double t) const
{
  const double c = frequency * (t - t_start);
  return c - std::floor(c);
}

long CycleClock::cycle(double t) const
{
  return static_cast<long>(std::floor(frequency * (t - t_start)));
}

PhaseTrace phase_average(const std::vector<double>& t, const std::vector<double>& value,
                         const CycleClock& clock, int n_bins)
{
  // Per cycle and bin: sum and count, so that every cycle weighs the same.
  std::map<long, std::vector<std::pair<double, int>>> cycles;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!clock.used(t[i]))
      continue;
    auto& bins = cycles[clock.cycle(t[i])];
    if (bins.empty())
      bins.assign(n_bins, {0.0, 0});
    const int b = std::min(n_bins - 1, static_cast<int>(clock.phase(t[i]) * n_bins));
    bins[b].first += value[i];
    ++bins[b].second;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  PhaseTrace out;
  out.cycles = static_cast<int>(cycles.size());
  for (int b = 0; b < n_bins; ++b) {
    double sum = 0.0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
    int n = 0;
    for (const auto& [c, bins] : cycles) {
      if (bins[b].second == 0)
        continue;
      const double m = bins[b].first / bins[b].second;
      sum += m;
      lo = std::min(lo, m);
      hi = std::max(hi, m);
      ++n;
    }
    out.phase.push_back((b + 0.5) / n_bins);
    out.mean.push_back(n > 0 ? sum / n : nan);
    out.min.push_back(n > 0 ? lo : nan);
    out.max.push_back(n > 0 ? hi : nan);
  }
  return out;
}

bool in_phase_window(double phase, double centre, double half_width)
{
  double d = std::abs(phase - centre);
  d = std::min(d, 1.0 - d);
  return d <= half_width;
}

double phase_window_mean(const std::vector<double>& t, const std::vector<double>& value,
                         const CycleClock& clock, double centre, double half_width)
{
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (clock.used(t[i]) && in_phase_window(clock.phase(t[i]), centre, half_width)) {
      sum += value[i];
      ++n;
    }
  return n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

} // namespace beltsim::analysis
