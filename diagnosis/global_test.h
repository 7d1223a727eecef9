#pragma once
// Step 3 of the diagnosis, first part: do recording and simulation differ at all?  The
// statistic is chi^2 = |W M (recording - simulation)|^2 over all cells, whitened by the noise
// model (noise_frame.h) with the fitted directions projected out.  Each whitened cell divides by
// a variance estimated from a few cycles, so its square follows F(1, nu), not chi^2_1: with
// nu = (cycles - 1) x the bins the variance is smoothed over, the sum of N such squares has mean
// N nu/(nu - 2) and variance 2 N nu^2 (nu - 1) / ((nu - 2)^2 (nu - 4)), and is referred to the
// scaled chi^2 with these two moments (Satterthwaite 1946).  A bootstrap over cycles cannot
// stand in: with fewer cycles than cells it has only cycles - 1 degrees of freedom and far
// heavier tails than the statistic.

#include "diagnosis/cell_estimate.h"

#include <Eigen/Dense>
#include <cstddef>
#include <vector>

namespace beltsim::diagnosis {

// z-scores of the recording against the simulation, cell by cell (the map).
std::vector<double> z_scores(const CellEstimate& recording, const CellEstimate& simulation);

struct GlobalTest
{
  double chi2 = 0.0;      // whitened, projected sum of squares
  double null_mean = 0.0; // its mean without a mismatch
  double p_value = 1.0;
  std::size_t cells = 0; // degrees of freedom: cells less fitted directions
};

// `nuisance`: the directions of fitted parameters (cells x parameters, in the cells' units).
GlobalTest global_test(const CycleCells& recording, const CellEstimate& simulation,
                       const Eigen::MatrixXd& nuisance);

} // namespace beltsim::diagnosis
