#include "diagnosis/candidates.h"

#include "diagnosis/distributions.h"
#include "diagnosis/mechanism_fit.h"

#include <algorithm>
#include <cmath>

namespace beltsim::diagnosis {
namespace {

// The strongest candidate not `taken` that is significant in `residual` with the directions of
// `span` projected out of its signature, Bonferroni over the candidates not taken; empty if
// none.  `cells` and `rec` are the recording as the residual aligns it.
Besides strongest_besides(const std::vector<Candidate>& candidates,
                          const std::vector<std::string>& taken, const Eigen::MatrixXd& span,
                          const Eigen::VectorXd& residual, const ProjectedFrame& frame,
                          const CycleCells& cells, const CellEstimate& rec, double alpha)
{
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(span);
  const Eigen::MatrixXd basis =
      qr.householderQ() * Eigen::MatrixXd::Identity(span.rows(), span.cols());
  Besides out;
  const double others = static_cast<double>(candidates.size() - taken.size());
  for (const Candidate& c : candidates) {
    const Mechanism& m = *c.mechanism;
    if (std::find(taken.begin(), taken.end(), m.name()) != taken.end())
      continue;
    const Eigen::VectorXd z = c.signature - basis * (basis.transpose() * c.signature);
    if (z.norm() <= 1e-6 * c.signature.norm())
      continue; // within the span: nothing of its own
    const Score s = score_test(residual, z);
    if ((m.lower() >= 0.0 && s.step < 0.0) || (m.upper() <= 0.0 && s.step > 0.0))
      continue;
    const double p =
        std::min(1.0, others * robust_score_p(frame, residual, z.normalized(), cells, rec));
    if (p < alpha && s.lm > out.lm) {
      out = {};
      out.mechanism = m.name();
      out.lm = s.lm;
      out.p_value = p;
      out.step_estimate = m.reported(std::clamp(s.step, m.lower(), m.upper()));
    }
  }
  return out;
}

} // namespace

std::vector<double> difference(const std::vector<double>& a, const std::vector<double>& b)
{
  std::vector<double> d(a.size());
  for (std::size_t k = 0; k < a.size(); ++k)
    d[k] = a[k] - b[k];
  return d;
}

double robust_score_p(const ProjectedFrame& frame, const Eigen::VectorXd& residual,
                      const Eigen::VectorXd& e, const CycleCells& cycles, const CellEstimate& rec,
                      double bias)
{
  const Eigen::VectorXd w = frame.weights(e);
  const std::size_t n_phase = static_cast<std::size_t>(cycles.pads) * cycles.bins;
  const double n = static_cast<double>(cycles.rows());
  double model = 0.0, empirical = 0.0;
  for (std::size_t k = 0; k < rec.variance.size(); ++k) {
    const double part = w(k) * w(k) * rec.variance[k];
    model += part;
    if (k >= n_phase)
      empirical += part; // drift cells: one regression per recording, no per-cycle value
  }
  for (const std::vector<double>& row : cycles.value) {
    double s = 0.0;
    for (std::size_t k = 0; k < n_phase; ++k)
      s += w(k) * (row[k] - rec.mean[k]);
    empirical += s * s / (n * (n - 1.0));
  }
  const double t = e.dot(residual) - bias;
  const double variance = std::max(1e-12, 1.0 - model + empirical);
  return f1_survival(t * t / variance, n - 1.0);
}

Candidate score_candidate(const Mechanism& m, const SimulationModel& model,
                          const std::vector<std::size_t>& all, const ProjectedFrame& frame,
                          const Eigen::VectorXd& residual)
{
  Candidate c;
  c.mechanism = c.library = &m;
  c.signature = projected_change(m, model, all, frame, m.step()) / m.step();
  const Eigen::VectorXd& z = c.signature;
  const SignatureNoise noise = signature_noise(m, model, all, frame, z);
  const double z2 = z.squaredNorm();
  c.reliability = noise.reliability(z2);
  c.score = score_test(residual, z);
  c.explains = c.score.lm;
  // Perturbed runs share base runs with the simulated mean: their signature's noise has the
  // covariance c with the residual, a bias of z'r that the score takes out (as the fit does).
  // What the fitted effect removes of chi^2 is the signal's share, (z'r - c)^2 / (z'z - v).
  if (noise.covariance != 0.0 && z2 > 0.0) {
    const double t = z.dot(residual) - noise.covariance;
    c.bias = noise.covariance / std::sqrt(z2);
    c.score.lm = t * t / z2;
    c.score.step = t / noise.signal(z2);
    c.explains = t * t / noise.signal(z2);
  }
  // One-sided where the parameter is: a noise floor, hysteresis, creep or saturation the
  // residual asks to be negative explains nothing.
  if ((m.lower() >= 0.0 && c.score.step < 0.0) || (m.upper() <= 0.0 && c.score.step > 0.0))
    c.score.lm = 0.0;
  c.library_lm = c.score.lm;
  c.library_estimate = m.reported(std::clamp(c.score.step, m.lower(), m.upper()));
  return c;
}

double explained_with_partners(const std::vector<Candidate>& candidates, std::size_t best,
                               int partners, const Eigen::VectorXd& residual,
                               const ProjectedFrame& frame, const CycleCells& cells,
                               const CellEstimate& rec, double alpha)
{
  std::vector<std::string> taken{candidates[best].mechanism->name()};
  Eigen::MatrixXd span = candidates[best].signature;
  double explained = candidates[best].explains;
  for (int k = 0; k < partners; ++k) {
    const Besides b =
        strongest_besides(candidates, taken, span, residual, frame, cells, rec, alpha);
    if (b.mechanism.empty())
      break;
    explained += b.lm;
    const auto partner = std::find_if(candidates.begin(), candidates.end(), [&](const auto& c) {
      return c.mechanism->name() == b.mechanism;
    });
    taken.push_back(b.mechanism);
    span.conservativeResize(Eigen::NoChange, span.cols() + 1);
    span.col(span.cols() - 1) = partner->signature;
  }
  return explained;
}

Besides besides_the_fitted(const std::vector<Candidate>& candidates,
                           const std::vector<Effect>& fitted, const SimulationModel& model,
                           const CellEstimate& sim, const std::vector<std::size_t>& all,
                           const ProjectedFrame& frame, const CycleCells& cells,
                           const CellEstimate& rec, double alpha)
{
  const Eigen::VectorXd residual = frame.reduce(difference(rec.mean, sim.mean));
  Eigen::MatrixXd own(residual.size(), static_cast<Eigen::Index>(fitted.size()));
  std::vector<std::string> taken;
  for (std::size_t j = 0; j < fitted.size(); ++j) {
    const Mechanism& m = *fitted[j].mechanism;
    const SimulationModel given = given_all_but(fitted, j, model);
    const double u = fitted[j].u, h = 0.1 * std::abs(m.step());
    const double lo = std::max(m.lower(), u - h), hi = std::min(m.upper(), u + h);
    own.col(static_cast<Eigen::Index>(j)) =
        projected_change(m, given, all, frame, hi) - projected_change(m, given, all, frame, lo);
    taken.push_back(m.name());
  }
  return strongest_besides(candidates, taken, own, residual, frame, cells, rec, alpha);
}

} // namespace beltsim::diagnosis
