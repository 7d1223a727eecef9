#pragma once
// A run's pad traces cut into drive cycles and phase bins: the cells the diagnosis compares.
// Every cycle weighs the same, as in analysis::phase_average, but the cycles are kept apart so
// that their spread gives the noise (docs/diagnosis.md, step 2).

#include "analysis/phase_average.h"
#include "analysis/series.h"

#include <vector>

namespace beltsim::diagnosis {

// Cell p * bins + b is phase bin b of pad p.
struct CycleCells
{
  int pads = 0;
  int bins = 0;
  std::vector<long> cycle;                // the clock's cycle number of each row
  std::vector<double> time;               // mid-time of each row's cycle [s]
  std::vector<std::vector<double>> value; // [row][cell]: mean of the cell's samples [Pa]

  std::size_t rows() const { return value.size(); }
};

// The complete cycles (every bin of every pad holds a sample) among the samples the clock uses.
// All pads are sampled at the same times or not; each is binned on its own.
CycleCells cycle_cells(const std::vector<analysis::Series>& pads, const analysis::CycleClock& clock,
                       int bins);

// The rows whose cycle number lies in [first, last).
CycleCells select_cycles(const CycleCells& cells, long first, long last);

// Only the pads `keep` (indices, in that order).
CycleCells select_pads(const CycleCells& cells, const std::vector<int>& keep);

} // namespace beltsim::diagnosis
