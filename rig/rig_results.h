#pragma once
// What a rig run measured, reduced to the paper's quantities: pad traces (Figs 7-9) averaged
// over the cycle phase, pad means in the open and closed state, and the load profiles along the
// sides (Figs 10-12) with their maximum, mean and peak position.  The reduction takes the
// measurements as plain data (RigRecording), not the simulation, so that it serves any run of
// the rig: restarted, synthetic, or recorded elsewhere.

#include "analysis/cycle_statistics.h"
#include "analysis/profile_summary.h"
#include "analysis/series.h"

#include <string>
#include <vector>

namespace beltsim::rig {

// Load profiles of both sides, averaged over the open and the closed phase window.
struct SideProfiles
{
  std::vector<double> distance; // bin centres from the junction [m]
  std::vector<double> left_open, left_closed, right_open, right_closed; // [Pa]
};

struct RigRecording
{
  // The left side's pads, then the right side's in the same order, each named "<side>
  // <position>" ("left bottom", ...).  A sample is the mean pressure [Pa] over the sample
  // interval that ends at its time stamp [s].
  std::vector<analysis::Series> pads;
  double sample_interval = 1e-3; // [s]
  SideProfiles profiles;
  analysis::CycleClock clock;
  analysis::PhaseWindow open, closed;
  double loaded_length = 0.13; // L: the profile summaries take the bins within it [m]
};

struct PadResult
{
  std::string name;
  std::vector<double> time;        // sample mid-points [s]
  std::vector<double> pressure;    // [Pa]
  analysis::PhaseTrace trace;      // over the used cycles
  double open_mean = 0.0;          // [Pa] in the open phase window
  double closed_mean = 0.0;        // [Pa]
  double dominant_frequency = 0.0; // of the used samples [Hz]
};

struct ProfileResult : SideProfiles
{
  std::vector<double> open, closed;                      // mean of both sides [Pa]
  analysis::ProfileSummary open_summary, closed_summary; // of the two-side means
};

struct RigResults
{
  std::vector<PadResult> pads; // left bottom, left top, right bottom, right top, bottom, top
  ProfileResult profile;
  int cycles_used = 0;
};

// `phase_bins`: bins of the phase-averaged traces.
RigResults analyse_rig(const RigRecording& recording, int phase_bins = 20);

} // namespace beltsim::rig
