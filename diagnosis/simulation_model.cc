#include "diagnosis/simulation_model.h"

namespace beltsim::diagnosis {

SimulationModel::SimulationModel(std::vector<PadTraces> seeds, analysis::CycleClock clock, int bins)
    : seeds_(std::move(seeds)), clock_(clock), bins_(bins), base_(cells(nullptr, 0.0))
{
}

CellEstimate SimulationModel::cells(const Mechanism* mechanism, double u) const
{
  std::vector<CycleCells> per_seed;
  for (std::size_t s = 0; s < seeds_.size(); ++s)
    per_seed.push_back(
        cycle_cells(mechanism ? mechanism->apply(seeds_[s], s, u) : seeds_[s], clock_, bins_));
  return simulation_estimate(per_seed);
}

std::vector<double> SimulationModel::seed_cells(std::size_t k) const
{
  return simulation_estimate({cycle_cells(seeds_.at(k), clock_, bins_)}).mean;
}

} // namespace beltsim::diagnosis
