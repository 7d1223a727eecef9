#include "analysis/cycle_statistics.h"

#include "analysis/spectrum.h"

namespace beltsim::analysis {

CycleStatistics cycle_statistics(const Series& s, const CycleClock& clock,
                                 const std::vector<PhaseWindow>& windows, int phase_bins,
                                 double sample_interval)
{
  CycleStatistics out;
  out.trace = phase_average(s.time, s.value, clock, phase_bins);
  for (const PhaseWindow& w : windows)
    out.window_means.push_back(phase_window_mean(s.time, s.value, clock, w.centre, w.half_width));
  std::vector<double> used;
  for (std::size_t i = 0; i < s.time.size(); ++i)
    if (clock.used(s.time[i]))
      used.push_back(s.value[i]);
  out.dominant_frequency = dominant_frequency(used, sample_interval);
  return out;
}

} // namespace beltsim::analysis
