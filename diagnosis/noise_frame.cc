#include "diagnosis/noise_frame.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace beltsim::diagnosis {

ProjectedFrame noise_frame(const std::vector<double>& recording_variance,
                           const CellEstimate& simulation, const std::vector<std::size_t>& index,
                           int bins, const Eigen::MatrixXd& nuisance)
{
  const std::size_t n_phase = simulation.mean.size() / (bins + 1) * bins;
  std::vector<double> sigma(index.size());
  std::map<std::size_t, SharedError> offsets, swings;
  for (std::size_t k = 0; k < index.size(); ++k) {
    const std::size_t c = index[k];
    double var = recording_variance[k] + simulation.variance[c];
    if (c < n_phase) {
      const std::size_t pad = c / bins;
      SharedError& offset = offsets[pad];
      offset.cells.push_back(k);
      offset.variance = simulation.packing[c];
      SharedError& swing = swings[pad];
      swing.cells.push_back(k);
      swing.loading.push_back(simulation.swing_loading[c]);
      swing.variance = simulation.swing_packing[pad];
    } else {
      var += simulation.packing[c]; // a drift cell is a group of one
    }
    sigma[k] = std::sqrt(std::max(var, 1e-300));
  }
  std::vector<SharedError> shared;
  for (auto* groups : {&offsets, &swings})
    for (auto& [pad, error] : *groups)
      shared.push_back(std::move(error));
  return ProjectedFrame(std::move(sigma), std::move(shared), nuisance);
}

} // namespace beltsim::diagnosis
