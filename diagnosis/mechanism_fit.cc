#include "diagnosis/mechanism_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace beltsim::diagnosis {
namespace {

constexpr double z_detect = 3.0;
constexpr double chi2_95 = 3.841458820694124; // chi^2_1 quantile at 0.95

// Smallest t in (0, 1] of the segment a -> b at which g reaches `level`; g(a) < level <= g(b).
template <class G>
double crossing(G g, double a, double b, double level)
{
  for (int k = 0; k < 40; ++k) {
    const double m = 0.5 * (a + b);
    (g(m) >= level ? b : a) = m;
  }
  return 0.5 * (a + b);
}

} // namespace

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
                       const std::vector<std::size_t>& index, const ProjectedFrame& frame)
{
  const auto norm = [&](double u) { return projected_change(m, model, index, frame, u).norm(); };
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
                           const ProjectedFrame& frame)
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
  const Score s = score_test(base_residual, signature);
  const double se = s.information > 0.0 ? 1.0 / std::sqrt(s.information) : m.step();
  const double gn = std::clamp(s.step, m.lower(), m.upper());

  // Golden-section search on a bracket that holds today's model and the Gauss-Newton step.
  double a = std::max(m.lower(), std::min(0.0, gn) - 3.0 * se);
  double b = std::min(m.upper(), std::max(0.0, gn) + 3.0 * se);
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = chi2(c), fd = chi2(d);
  while (b - a > 1e-4 * se) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - g * (b - a), fc = chi2(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + g * (b - a), fd = chi2(d);
    }
  }
  MechanismFit fit;
  fit.u = 0.5 * (a + b);
  fit.chi2 = chi2(fit.u);
  fit.dof = frame.degrees_of_freedom() > 1 ? frame.degrees_of_freedom() - 1 : 1;
  const double scale = std::max(1.0, fit.chi2 / fit.dof);
  const double level = fit.chi2 + chi2_95 * scale;
  // Each end: step outwards until chi^2 exceeds the level (or the range ends), then bisect.
  const auto bound = [&](double dir, double limit) {
    const double room = std::abs(limit - fit.u);
    double t = std::min(se, room);
    while (chi2(fit.u + dir * t) < level) {
      if (t >= room)
        return limit; // the interval reaches the end of the physical range
      t = std::min(2.0 * t, room);
    }
    return fit.u + dir * crossing([&](double x) { return chi2(fit.u + dir * x); }, 0.0, t, level);
  };
  fit.low = bound(-1.0, m.lower());
  fit.high = bound(1.0, m.upper());
  return fit;
}

} // namespace beltsim::diagnosis
