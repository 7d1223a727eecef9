#pragma once
// The simulation as the diagnosis sees it: the seeds' pad traces and the cells they give, as
// simulated or with a mechanism of some size applied to every seed.

#include "analysis/phase_average.h"
#include "diagnosis/cell_estimate.h"
#include "diagnosis/mechanism.h"

#include <utility>
#include <vector>

namespace beltsim::diagnosis {

class SimulationModel
{
public:
  SimulationModel(std::vector<PadTraces> seeds, analysis::CycleClock clock, int bins);

  // The cells of the seeds with `mechanism` at u applied (nullptr: as simulated).
  CellEstimate cells(const Mechanism* mechanism, double u) const;
  const CellEstimate& base() const { return base_; }
  // The simulation given a fitted effect that acts before (`with`: on the seeds) or after
  // (`followed_by`: on every trace a mechanism gives, a sensor's on the drive's) the mechanism
  // that `cells` applies; effects after it act in the order they were added.  `mechanism` must
  // outlive the model.
  SimulationModel with(const Mechanism& mechanism, double u) const;
  SimulationModel followed_by(const Mechanism& mechanism, double u) const;
  // The cells of seed k alone, as simulated.
  std::vector<double> seed_cells(std::size_t k) const;
  // Without the effects of `followed_by`, which only cells and seed_cells apply.
  const std::vector<PadTraces>& seeds() const { return seeds_; }
  const analysis::CycleClock& clock() const { return clock_; }

private:
  PadTraces trace(std::size_t seed, const Mechanism* mechanism, double u) const;

  std::vector<PadTraces> seeds_;
  std::vector<std::pair<const Mechanism*, double>> after_;
  analysis::CycleClock clock_;
  int bins_;
  CellEstimate base_;
};

} // namespace beltsim::diagnosis
