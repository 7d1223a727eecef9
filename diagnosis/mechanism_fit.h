#pragma once
// Step 6 of the diagnosis: the size of the chosen mechanism, and what the recording would have
// shown of each.  Both compare the cells of the simulation with the mechanism applied against
// the recording, whitened and with the fitted nuisance directions projected out, on a chosen
// subset of the cells (the training cycles and pads for the fit).

#include "diagnosis/cell_estimate.h"
#include "diagnosis/mechanism.h"
#include "diagnosis/score_test.h"
#include "diagnosis/simulation_model.h"

#include <algorithm>
#include <cstddef>
#include <functional>
#include <vector>

namespace beltsim::diagnosis {

// The entries `index` of `v`.
std::vector<double> pick(const std::vector<double>& v, const std::vector<std::size_t>& index);

// The cells `index` of the model's cells with the mechanism at u, minus the base simulation's,
// whitened and projected.
Eigen::VectorXd projected_change(const Mechanism& m, const SimulationModel& model,
                                 const std::vector<std::size_t>& index, const ProjectedFrame& frame,
                                 double u);

// The noise of a signature from perturbed runs, whitened and projected like `signature` (its
// change per unit u), per unit u: the variance of the mean signature, from the runs' spread
// about it, and its covariance with the residual, which it has through the base runs that it
// and the simulated mean share.  Zero for an exact operator.
// A signature's reliability is taken as this at least wherever it corrects a score, a fit, a
// limit or a cosine: v from a few runs is noisy itself, and a correction by it keeps half the
// signature.
inline constexpr double reliability_floor = 0.5;

struct SignatureNoise
{
  double variance = 0.0;
  double covariance = 0.0;

  // Of a signature whose whitened square is z2: the share that is not noise (0 to 1), and the
  // signal's square z2 - v, kept at the floor's share of z2 at least.
  double reliability(double z2) const
  {
    return z2 > 0.0 ? std::clamp(1.0 - variance / z2, 0.0, 1.0) : 1.0;
  }
  double signal(double z2) const { return z2 - std::min(variance, (1.0 - reliability_floor) * z2); }
};

SignatureNoise signature_noise(const Mechanism& m, const SimulationModel& model,
                               const std::vector<std::size_t>& index, const ProjectedFrame& frame,
                               const Eigen::VectorXd& signature);

// The smallest change of u whose projected change has norm z_detect, i.e. that the score test
// would show at that z (3: issue 14's definition), in the directions the mechanism's range
// allows, counting only the signal of a signature from perturbed runs (`reliability`, half of
// it at least); +inf if none within its range.
double detection_limit(const Mechanism& m, const SimulationModel& model,
                       const std::vector<std::size_t>& index, const ProjectedFrame& frame,
                       double reliability = 1.0, double z_detect = 3.0);

struct MechanismFit
{
  double u = 0.0;   // estimate
  double low = 0.0; // 95 % confidence interval of u
  double high = 0.0;
  double chi2 = 0.0;                  // at the estimate
  std::size_t dof = 0;                // cells - nuisance parameters - 1
  double signature_sd = 0.0;          // of u, from the noise of the signature's runs
  double signature_reliability = 1.0; // the signature's share of its own whitened square
};

// Starts from the Gauss-Newton step of the score test, then minimises chi^2(u) with the exact
// operator (or the linear DEM response) on a bracket about it.  `recording` holds the recorded
// cells in the order of `index`.  The interval is where chi^2
// stays within 3.84 s^2 of its minimum, s^2 = max(1, chi2 / dof): the noise model's scale is
// estimated, and where the fit leaves more than noise the interval widens accordingly.  Without
// `interval` only the estimate is found (low = high = u): most of the cost is the interval's.
MechanismFit fit_mechanism(const Mechanism& m, const SimulationModel& model,
                           const std::vector<std::size_t>& index,
                           const std::vector<double>& recording, const ProjectedFrame& frame,
                           bool interval = true);

// A signature from perturbed runs (Mechanism::signature_runs() of at least 2) carries their
// noise, which chi^2(u) does not see.  Its share of the estimate's spread is the jackknife over
// the runs (`refit` gives the estimate with a mechanism), and each end of the interval moves out
// by its Student t (runs - 1) 95 % quantile, in quadrature with chi^2's half-width.
void widen_for_signature_noise(MechanismFit& fit, const Mechanism& m,
                               const std::function<double(const Mechanism&)>& refit);

} // namespace beltsim::diagnosis
