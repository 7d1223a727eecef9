#include "diagnosis/mechanism_fit.h"

#include "diagnosis/distributions.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace beltsim::diagnosis {
namespace {

constexpr double chi2_95 = 3.841458820694124; // chi^2_1 quantile at 0.95

// Smallest t in (0, 1] of the segment a -> b at which g reaches `level`; g(a) < level <= g(b).
template <class G>
double crossing(G g, double a, double b, double level)
{
  // To a millionth of the bracket: an interval's end or a limit needs no more.
  for (int k = 0; k < 20; ++k) {
    const double m = 0.5 * (a + b);
    (g(m) >= level ? b : a) = m;
  }
  return 0.5 * (a + b);
}

} // namespace

SignatureNoise signature_noise(const Mechanism& m, const SimulationModel& model,
                               const std::vector<std::size_t>& index, const ProjectedFrame& frame,
                               const Eigen::VectorXd& signature)
{
  const std::vector<std::size_t> seeds = m.signature_seeds();
  const double n = static_cast<double>(seeds.size());
  if (seeds.size() < 2)
    return {};
  const std::vector<double> mean = pick(model.base().mean, index);
  std::vector<Eigen::VectorXd> run, base;
  Eigen::VectorXd base_mean = Eigen::VectorXd::Zero(signature.size());
  for (std::size_t s : seeds) {
    // Run s's own signature, from the mean of the others.
    const Eigen::VectorXd others =
        projected_change(*m.without_run(s), model, index, frame, m.step()) / m.step();
    run.push_back(n * signature - (n - 1.0) * others);
    std::vector<double> d = pick(model.seed_cells(s), index);
    for (std::size_t k = 0; k < d.size(); ++k)
      d[k] -= mean[k];
    base.push_back(frame.reduce(d));
    base_mean += base.back() / n;
  }
  SignatureNoise out;
  const double m_seeds = static_cast<double>(model.seeds().size());
  for (std::size_t i = 0; i < run.size(); ++i) {
    out.variance += (run[i] - signature).squaredNorm() / (n * (n - 1.0));
    // A run's difference holds minus its base run, the residual minus 1/m of it.
    out.covariance -= (run[i] - signature).dot(base[i] - base_mean) / (n - 1.0) / m_seeds;
  }
  return out;
}

std::vector<double> pick(const std::vector<double>& v, const std::vector<std::size_t>& index)
{
  std::vector<double> out;
  out.reserve(index.size());
  for (std::size_t i : index)
    out.push_back(v[i]);
  return out;
}

Eigen::VectorXd projected_change(const Mechanism& m, const SimulationModel& model,
                                 const std::vector<std::size_t>& index, const ProjectedFrame& frame,
                                 double u)
{
  std::vector<double> d = pick(model.cells(&m, u).mean, index);
  const std::vector<double> base = pick(model.base().mean, index);
  for (std::size_t k = 0; k < d.size(); ++k)
    d[k] -= base[k];
  return frame.reduce(d);
}

double detection_limit(const Mechanism& m, const SimulationModel& model,
                       const std::vector<std::size_t>& index, const ProjectedFrame& frame,
                       double reliability, double z_detect)
{
  // What of a signature from perturbed runs is their noise shows no change of the parameter;
  // the reliability is taken as half at least, as in the fit (v from few runs is itself noisy).
  const double signal = std::sqrt(std::max(reliability_floor, reliability));
  const auto norm = [&](double u) {
    return signal * projected_change(m, model, index, frame, u).norm();
  };
  double best = std::numeric_limits<double>::infinity();
  for (double bound : {m.upper(), m.lower()}) {
    if (bound == 0.0)
      continue;
    const double dir = bound > 0.0 ? 1.0 : -1.0;
    const double slope = norm(dir * m.step()) / m.step();
    double hi = slope > 0.0 ? std::min(std::abs(bound), z_detect / slope) : std::abs(bound);
    while (norm(dir * hi) < z_detect && hi < std::abs(bound))
      hi = std::min(2.0 * hi, std::abs(bound));
    if (norm(dir * hi) < z_detect)
      continue;
    const double u = crossing([&](double t) { return norm(dir * t); }, 0.0, hi, z_detect);
    best = std::min(best, std::abs(m.reported(dir * u) - m.reported(0.0)));
  }
  return best;
}

MechanismFit fit_mechanism(const Mechanism& m, const SimulationModel& model,
                           const std::vector<std::size_t>& index, const std::vector<double>& rec,
                           const ProjectedFrame& frame, bool interval)
{
  const auto chi2 = [&](double u) {
    std::vector<double> d = pick(model.cells(&m, u).mean, index);
    for (std::size_t k = 0; k < d.size(); ++k)
      d[k] = rec[k] - d[k];
    return frame.reduce(d).squaredNorm();
  };
  // Gauss-Newton from the secant signature at today's model.
  const Eigen::VectorXd base_residual = [&] {
    std::vector<double> d = pick(model.base().mean, index);
    for (std::size_t k = 0; k < d.size(); ++k)
      d[k] = rec[k] - d[k];
    return frame.reduce(d);
  }();
  const Eigen::VectorXd signature = projected_change(m, model, index, frame, m.step()) / m.step();
  // Errors in variables: with a signature z + e whose noise e has variance v and covariance c
  // with the residual, E|r - u (z + e)|^2 = |r - u z|^2 + u^2 v - 2 u c.  The corrected chi^2
  // takes both out (else the estimate is attenuated towards 0); it keeps half the signature's
  // curvature at least.
  const SignatureNoise noise = signature_noise(m, model, index, frame, signature);
  const double z2 = signature.squaredNorm();
  const double v = z2 - noise.signal(z2);
  const auto corrected = [&](double u) { return chi2(u) + 2.0 * u * noise.covariance - u * u * v; };
  const Score s = score_test(base_residual, signature);
  const double information = s.information * (z2 > 0.0 ? (z2 - v) / z2 : 1.0);
  const double se = information > 0.0 ? 1.0 / std::sqrt(information) : m.step();
  const double gn =
      std::clamp(z2 > v ? (signature.dot(base_residual) - noise.covariance) / (z2 - v) : s.step,
                 m.lower(), m.upper());

  // Golden-section search on a bracket that holds today's model and the Gauss-Newton step.
  double a = std::max(m.lower(), std::min(0.0, gn) - 3.0 * se);
  double b = std::min(m.upper(), std::max(0.0, gn) + 3.0 * se);
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = corrected(c), fd = corrected(d);
  while (b - a > 1e-4 * se) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - g * (b - a), fc = corrected(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + g * (b - a), fd = corrected(d);
    }
  }
  MechanismFit fit;
  fit.u = 0.5 * (a + b);
  fit.chi2 = corrected(fit.u);
  fit.signature_reliability = z2 > 0.0 ? 1.0 - v / z2 : 1.0;
  fit.dof = frame.degrees_of_freedom() > 1 ? frame.degrees_of_freedom() - 1 : 1;
  if (!interval) {
    fit.low = fit.high = fit.u;
    return fit;
  }
  const double scale = std::max(1.0, fit.chi2 / fit.dof);
  const double level = fit.chi2 + chi2_95 * scale;
  // Each end: step outwards until chi^2 exceeds the level (or the range ends), then bisect.
  const auto bound = [&](double dir, double limit) {
    const double room = std::abs(limit - fit.u);
    double t = std::min(se, room);
    while (corrected(fit.u + dir * t) < level) {
      if (t >= room)
        return limit; // the interval reaches the end of the physical range
      t = std::min(2.0 * t, room);
    }
    return fit.u +
           dir * crossing([&](double x) { return corrected(fit.u + dir * x); }, 0.0, t, level);
  };
  fit.low = bound(-1.0, m.lower());
  fit.high = bound(1.0, m.upper());
  return fit;
}

void widen_for_signature_noise(MechanismFit& fit, const Mechanism& m,
                               const std::function<double(const Mechanism&)>& refit)
{
  const std::vector<std::size_t> seeds = m.signature_seeds();
  if (seeds.size() < 2)
    return;
  std::vector<double> u;
  for (std::size_t s : seeds)
    u.push_back(refit(*m.without_run(s)));
  const double n = static_cast<double>(seeds.size());
  const double mean = std::accumulate(u.begin(), u.end(), 0.0) / n;
  double sq = 0.0;
  for (double x : u)
    sq += (x - mean) * (x - mean);
  fit.signature_sd = std::sqrt((n - 1.0) / n * sq);
  const double half = t_two_sided_quantile(0.05, n - 1.0) * fit.signature_sd;
  fit.low = std::max(m.lower(), fit.u - std::hypot(fit.u - fit.low, half));
  fit.high = std::min(m.upper(), fit.u + std::hypot(fit.high - fit.u, half));
}

} // namespace beltsim::diagnosis
