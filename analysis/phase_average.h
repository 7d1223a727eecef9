#pragma once
// Cycle-phase statistics of a sampled signal of an oscillation: the signal averaged over cycles
// (as the rig's pad traces, whose single cycles repeat in the paper's Figs 7-9), and means over a
// phase window such as the rig's open or closed state.

#include <vector>

namespace beltsim::analysis {

// Which samples count: phase φ = frac(f (t - t_start)); samples before t_start + discard are
// dropped (the first cycle, while the fill adjusts to the motion).
struct CycleClock
{
  double frequency = 2.5; // [Hz]
  double t_start = 0.0;   // start of the oscillation [s]
  double discard = 0.4;   // time after t_start not used [s]

  double phase(double t) const;
  long cycle(double t) const; // whole cycles since t_start
  bool used(double t) const { return t >= t_start + discard; }
};

struct PhaseTrace
{
  std::vector<double> phase; // bin centres, cycle fraction
  std::vector<double> mean;  // mean over cycles of each cycle's bin mean
  std::vector<double> min;   // smallest cycle's bin mean (the band of the plots)
  std::vector<double> max;
  int cycles = 0; // cycles that contributed
};

// Phase-binned trace over the used samples; bins no cycle reached hold NaN.
PhaseTrace phase_average(const std::vector<double>& t, const std::vector<double>& value,
                         const CycleClock& clock, int n_bins);

// Circular distance of phase φ from `centre` within `half_width` (cycle fractions).
bool in_phase_window(double phase, double centre, double half_width);

// Mean of the used samples whose phase lies in the window; NaN if there is none.
double phase_window_mean(const std::vector<double>& t, const std::vector<double>& value,
                         const CycleClock& clock, double centre, double half_width);

} // namespace beltsim::analysis
