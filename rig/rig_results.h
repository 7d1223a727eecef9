#pragma once
// What a rig run measured, reduced to the paper's quantities: pad traces (Figs 7-9) averaged
// over the cycle phase, pad means in the open and closed state, and the load profiles along the
// sides (Figs 10-12) with their maximum, mean and peak position.

#include "rig/phase_average.h"
#include "rig/profile_summary.h"
#include "rig/rig_simulation.h"

#include <string>
#include <vector>

namespace beltsim::rig {

struct PadResult
{
  std::string name;
  std::vector<double> time;        // sample mid-points [s]
  std::vector<double> pressure;    // [Pa]
  PhaseTrace trace;                // over the used cycles
  double open_mean = 0.0;          // [Pa] in the open phase window
  double closed_mean = 0.0;        // [Pa]
  double dominant_frequency = 0.0; // of the used samples [Hz]
};

struct ProfileResult
{
  std::vector<double> distance; // bin centres from the junction [m]
  std::vector<double> left_open, left_closed, right_open, right_closed; // [Pa]
  std::vector<double> open, closed;                                     // mean of both sides [Pa]
  ProfileSummary open_summary, closed_summary;                          // of the two-side means
};

struct RigResults
{
  std::vector<PadResult> pads; // left bottom, left top, right bottom, right top, bottom, top
  ProfileResult profile;
  int cycles_used = 0;
};

// `phase_bins`: bins of the phase-averaged traces.
RigResults analyse_rig(const RigSimulation& sim, int phase_bins = 20);

} // namespace beltsim::rig
