#include "diagnosis/joint_fit.h"

#include <algorithm>
#include <cmath>

namespace beltsim::diagnosis {
namespace {

// A conditional interval, widened about its estimate to the joint one.
void widen(MechanismFit& fit, const Mechanism& m, double factor)
{
  fit.low = std::max(m.lower(), fit.u - factor * (fit.u - fit.low));
  fit.high = std::min(m.upper(), fit.u + factor * (fit.high - fit.u));
}

// The simulation given `fixed` at u, in the order of the rig against `fitted`.
SimulationModel given(const SimulationModel& model, const Mechanism& fixed, double u,
                      const Mechanism& fitted)
{
  return fixed.kind() < fitted.kind() ? model.with(fixed, u) : model.followed_by(fixed, u);
}

} // namespace

JointFit fit_jointly(const Mechanism& first, double first_u, const Mechanism& second,
                     const SimulationModel& model, const ConditionalFit& fit,
                     const ProjectedSignature& signature)
{
  JointFit out;
  double u = first_u, v = 0.0;
  const double tol_u = 1e-3 * std::abs(first.step()), tol_v = 1e-3 * std::abs(second.step());
  for (out.sweeps = 1; out.sweeps <= 50; ++out.sweeps) {
    const double v_next = fit(second, given(model, first, u, second)).u;
    const double u_next = fit(first, given(model, second, v_next, first)).u;
    const bool still = std::abs(u_next - u) < tol_u && std::abs(v_next - v) < tol_v;
    u = u_next, v = v_next;
    if (still)
      break;
  }
  out.sweeps = std::min(out.sweeps, 50);
  const SimulationModel given_first = given(model, first, u, second),
                        given_second = given(model, second, v, first);
  out.first = fit(first, given_second);
  out.second = fit(second, given_first);
  const Eigen::VectorXd a = signature(first, given_second), b = signature(second, given_first);
  const double norms = a.norm() * b.norm();
  out.cosine = norms > 0.0 ? a.dot(b) / norms : 0.0;
  const double factor = 1.0 / std::sqrt(std::max(1e-6, 1.0 - out.cosine * out.cosine));
  widen(out.first, first, factor);
  widen(out.second, second, factor);
  widen_for_signature_noise(out.first, first,
                            [&](const Mechanism& m) { return fit(m, given_second).u; });
  widen_for_signature_noise(out.second, second,
                            [&](const Mechanism& m) { return fit(m, given_first).u; });
  return out;
}

SimulationModel jointly_applied(const Mechanism& a, double u_a, const Mechanism& b, double u_b,
                                const SimulationModel& model)
{
  const bool a_first = a.kind() < b.kind();
  return model.with(a_first ? a : b, a_first ? u_a : u_b)
      .with(a_first ? b : a, a_first ? u_b : u_a);
}

} // namespace beltsim::diagnosis
