#include "diagnosis/global_test.h"

#include "diagnosis/distributions.h"
#include "diagnosis/noise_frame.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace beltsim::diagnosis {

std::vector<double> z_scores(const CellEstimate& recording, const CellEstimate& simulation)
{
  std::vector<double> z(recording.mean.size());
  for (std::size_t k = 0; k < z.size(); ++k) {
    double var = recording.variance[k] + simulation.variance[k] + simulation.packing[k];
    const std::size_t pads = simulation.swing_packing.size(), n_phase = z.size() - pads;
    if (pads > 0 && k < n_phase) {
      const double a = simulation.swing_loading[k];
      var += simulation.swing_packing[k / (n_phase / pads)] * a * a;
    }
    z[k] = var > 0.0 ? (recording.mean[k] - simulation.mean[k]) / std::sqrt(var) : 0.0;
  }
  return z;
}

GlobalTest global_test(const CycleCells& recording, const CellEstimate& simulation,
                       const Eigen::MatrixXd& nuisance)
{
  const CellEstimate observed = recording_estimate(recording);
  std::vector<std::size_t> index(observed.mean.size());
  std::iota(index.begin(), index.end(), 0);
  const ProjectedFrame frame =
      noise_frame(observed.variance, simulation, index, recording.bins, nuisance);
  std::vector<double> d(observed.mean.size());
  for (std::size_t k = 0; k < d.size(); ++k)
    d[k] = observed.mean[k] - simulation.mean[k];
  GlobalTest out;
  out.chi2 = frame.reduce(d).squaredNorm();
  out.cells = frame.degrees_of_freedom();
  const double n = static_cast<double>(out.cells);
  const double nu = std::max(5.0, (recording.rows() - 1.0) * variance_smoothing_bins);
  out.null_mean = n * nu / (nu - 2.0);
  const double var = 2.0 * n * nu * nu * (nu - 1.0) / ((nu - 2.0) * (nu - 2.0) * (nu - 4.0));
  const double g = var / (2.0 * out.null_mean), h = 2.0 * out.null_mean * out.null_mean / var;
  out.p_value = chi2_survival(out.chi2 / g, h);
  return out;
}

} // namespace beltsim::diagnosis
