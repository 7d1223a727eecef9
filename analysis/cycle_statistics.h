#pragma once
// A signal of an oscillation reduced to what its cycles have in common: the phase-averaged
// trace, the mean within each phase window, and the frequency it oscillates at (that of the
// drive, if the signal follows it).

#include "analysis/phase_average.h"
#include "analysis/series.h"

#include <vector>

namespace beltsim::analysis {

// The samples whose circular phase distance from `centre` is at most `half_width` (both cycle
// fractions), e.g. the rig's open or closed state.
struct PhaseWindow
{
  double centre = 0.0;
  double half_width = 0.05;
};

struct CycleStatistics
{
  PhaseTrace trace;                 // over the used cycles
  std::vector<double> window_means; // one per window; NaN if no used sample lies in it
  double dominant_frequency = 0.0;  // of the used samples [Hz]
};

// Statistics of the samples `clock` uses.  `sample_interval` is the samples' uniform spacing [s],
// which the spectrum needs.
CycleStatistics cycle_statistics(const Series& s, const CycleClock& clock,
                                 const std::vector<PhaseWindow>& windows, int phase_bins,
                                 double sample_interval);

} // namespace beltsim::analysis
