// The simulation's noise model against packings whose spread is known: each packing offsets
// every pad and scales its swing (docs/diagnosis.md, step 2), as eight packings of the 10 mm rig
// showed (offset 7-12 % of a pad's level, swing scale 9-18 %).
#include "diagnosis/cell_estimate.h"
#include "diagnosis/cycle_cells.h"
#include "tests/diagnosis/synthetic_rig.h"

#include <gtest/gtest.h>

namespace beltsim::diagnosis {
namespace {

constexpr int bins = 20;

CellEstimate estimate_of(const testing::SyntheticRig& rig, int seeds, std::uint64_t seed)
{
  std::mt19937_64 rng(seed);
  std::vector<CycleCells> cells;
  for (const PadTraces& s : rig.simulation(rng, seeds))
    cells.push_back(cycle_cells(s, rig.simulation_clock(), bins));
  return simulation_estimate(cells);
}

TEST(SimulationEstimate, SeparatesAPackingsOffsetFromItsSwingScale)
{
  testing::SyntheticRig rig;
  rig.packing = 90.0;
  rig.swing_packing = 0.13;
  // 40 packings: the pooled variances have 4 x 39 degrees of freedom, a relative standard
  // error of sqrt(2 / 156) = 11 %; the tolerance is three of them.
  const CellEstimate e = estimate_of(rig, 40, 7);
  double offsets = 0.0;
  for (int p = 0; p < 4; ++p)
    offsets += e.packing[p * bins];
  // Another packing against the mean of 40: the variance of a packing's times 1 + 1/40.
  const double against_mean = 1.0 + 1.0 / 40;
  EXPECT_NEAR(offsets / (4 * 90.0 * 90.0 * against_mean), 1.0, 0.34);
  EXPECT_NEAR(e.swing_packing[0] / (0.13 * 0.13 * against_mean), 1.0, 0.34);
  // The swing's loading is the pad's cycle shape about its mean.
  EXPECT_NEAR(e.swing_loading[5], testing::SyntheticRig::swing(0, 5.5 / bins), 40.0);
}

TEST(SimulationEstimate, GivesASwingScaleToPackingsThatSwingAlikeAtItsPretestsLevel)
{
  // The swing term enters when an F test at 5 % finds the seeds' swing scales apart: over 100
  // sets of three packings that all swing alike it may enter in 5 % +- 3 sigma (binomial,
  // 2.2 %) of them; 300 sets gave 6.7 %.
  testing::SyntheticRig rig;
  rig.packing = 90.0;
  int included = 0;
  for (std::uint64_t draw = 0; draw < 100; ++draw)
    included += estimate_of(rig, 3, 500 + draw).swing_packing[0] > 0.0;
  EXPECT_LE(included, 11);
}

} // namespace
} // namespace beltsim::diagnosis
