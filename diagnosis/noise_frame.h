#pragma once
// The noise model of recording minus simulation as a whitening frame (docs/diagnosis.md,
// step 2): each cell's own variance (the recording's cycle-to-cycle spread and the simulation's
// seed-to-seed spread of the mean), the rig's packing as an offset and a swing scale shared by
// each pad's phase bins, and the fitted parameters' directions projected out.

#include "diagnosis/cell_estimate.h"
#include "diagnosis/score_test.h"

#include <cstddef>
#include <vector>

namespace beltsim::diagnosis {

// `index`: the simulation's (full-layout) cells that the recording's cells stand for, in the
// order of `recording_variance`; `nuisance`: one row per entry of `index`.
ProjectedFrame noise_frame(const std::vector<double>& recording_variance,
                           const CellEstimate& simulation, const std::vector<std::size_t>& index,
                           int bins, const Eigen::MatrixXd& nuisance);

} // namespace beltsim::diagnosis
