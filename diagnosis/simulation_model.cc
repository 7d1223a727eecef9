#include "diagnosis/simulation_model.h"

namespace beltsim::diagnosis {

SimulationModel::SimulationModel(std::vector<PadTraces> seeds, analysis::CycleClock clock, int bins)
    : seeds_(std::move(seeds)), clock_(clock), bins_(bins), base_(cells(nullptr, 0.0))
{
}

PadTraces SimulationModel::trace(std::size_t seed, const Mechanism* mechanism, double u) const
{
  PadTraces t = mechanism ? mechanism->apply(seeds_[seed], seed, u) : seeds_[seed];
  for (const auto& [effect, effect_u] : after_)
    t = effect->apply(t, seed, effect_u);
  return t;
}

CellEstimate SimulationModel::cells(const Mechanism* mechanism, double u) const
{
  std::vector<CycleCells> per_seed;
  for (std::size_t s = 0; s < seeds_.size(); ++s)
    per_seed.push_back(cycle_cells(trace(s, mechanism, u), clock_, bins_));
  return simulation_estimate(per_seed);
}

SimulationModel SimulationModel::with(const Mechanism& mechanism, double u) const
{
  SimulationModel given = *this; // keeps the followed_by effects
  for (std::size_t s = 0; s < seeds_.size(); ++s)
    given.seeds_[s] = mechanism.apply(seeds_[s], s, u);
  given.base_ = given.cells(nullptr, 0.0);
  return given;
}

SimulationModel SimulationModel::followed_by(const Mechanism& mechanism, double u) const
{
  SimulationModel given = *this;
  given.after_.emplace_back(&mechanism, u);
  given.base_ = given.cells(nullptr, 0.0);
  return given;
}

std::vector<double> SimulationModel::seed_cells(std::size_t k) const
{
  return simulation_estimate({cycle_cells(trace(k, nullptr, 0.0), clock_, bins_)}).mean;
}

} // namespace beltsim::diagnosis
