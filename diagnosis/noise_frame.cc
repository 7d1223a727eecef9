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
  std::map<std::size_t, SharedError> pads;
  for (std::size_t k = 0; k < index.size(); ++k) {
    const std::size_t c = index[k];
    double var = recording_variance[k] + simulation.variance[c];
    if (c < n_phase) {
      SharedError& pad = pads[c / bins];
      pad.cells.push_back(k);
      pad.variance = simulation.packing[c];
    } else {
      var += simulation.packing[c]; // a drift cell is a group of one
    }
    sigma[k] = std::sqrt(std::max(var, 1e-300));
  }
  std::vector<SharedError> shared;
  for (auto& [pad, error] : pads)
    shared.push_back(std::move(error));
  return ProjectedFrame(std::move(sigma), std::move(shared), nuisance);
}

} // namespace beltsim::diagnosis
