#pragma once
// The numbers compared per cell, with the variance of each: the recording's from its
// cycle-to-cycle spread, the simulation's from its seed-to-seed spread (docs/diagnosis.md,
// step 2).  Besides the pad x phase-bin cells every pad has one drift cell, the slope of its
// cycle mean over time [Pa/s]: creep under load and settling show there, and a phase average
// would hide them.

#include "diagnosis/cycle_cells.h"

#include <cstddef>
#include <vector>

namespace beltsim::diagnosis {

struct CellEstimate
{
  std::vector<double> mean;     // pads * bins phase cells, then pads drift cells
  std::vector<double> variance; // of each mean
  // Simulations only.  The rig's material is one more packing, whose difference from the mean
  // of the simulated ones no cycle-to-cycle spread of the recording shows.  A packing offsets a
  // pad's whole cycle and scales its swing (docs/diagnosis.md, step 2): `packing` is the
  // variance of the offset [Pa^2] in each of the pad's cells, `swing_packing` the variance of the
  // relative swing scale [-] per pad, both of another packing against the mean of m (a packing's
  // times 1 + 1/m: the mean errs by them too), and `swing_loading` what a unit scale adds to
  // each cell, the pad's cycle shape about its mean [Pa] (0 for drift cells).  What is left of a
  // packing's difference, cell by cell, is in `variance`.
  std::vector<double> packing;
  std::vector<double> swing_packing; // per pad
  std::vector<double> swing_loading;
};

// pads * bins phase cells and pads drift cells.
inline std::size_t feature_count(int pads, int bins)
{
  return static_cast<std::size_t>(pads) * (bins + 1);
}

// Phase bins averaged over for the recording's variance (circularly, centred): with ten cycles
// a single cell's variance has nine degrees of freedom, too few for a z-score to be normal.
inline constexpr int variance_smoothing_bins = 5;

// The recording: each cell's mean over the rows `rows` (repeats allowed: the bootstrap), the
// variance of that mean from the rows' spread; drift cells from a regression on cycle time.
CellEstimate recording_estimate(const CycleCells& cells, const std::vector<std::size_t>& rows);
CellEstimate recording_estimate(const CycleCells& cells);

// Cell means over seeds of each seed's cell means, with the variance of that mean from the
// seed-to-seed spread pooled over a pad's bins, and never below what the seeds' own
// cycle-to-cycle spread implies (with one seed that is all there is).  Each seed's difference
// from the mean is split, pad by pad, into an offset, a swing scale and the rest; the packing
// variances of the three are their seed-to-seed spreads less the cycle-to-cycle part.
CellEstimate simulation_estimate(const std::vector<CycleCells>& seeds);

} // namespace beltsim::diagnosis
