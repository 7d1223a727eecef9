#include "theory/krause_hettler_wedge.h"

#include <cmath>
#include <numbers>
#include <sstream>

namespace beltsim::theory {
namespace {

constexpr double pi = std::numbers::pi;

double degrees(double radians)
{
  return radians * 180.0 / pi;
}

// Friction acts against the wedge's motion: up the slip plane and up the wing
// in the active state, reversed in the passive state.  Flipping the sign of
// both friction angles turns every active formula into its passive twin.
double friction_sign(EarthPressureState state)
{
  return state == EarthPressureState::active ? 1.0 : -1.0;
}

std::string describe(const WedgeMaterial& m, const trough::TroughSection& g)
{
  std::ostringstream s;
  s << "wing angle " << degrees(g.wing_angle) << " deg, internal friction angle "
    << degrees(m.internal_friction_angle) << " deg, wall friction angle "
    << degrees(m.wall_friction_angle) << " deg, surcharge angle " << degrees(g.surcharge_angle)
    << " deg";
  return s.str();
}

} // namespace

KrauseHettlerWedge::KrauseHettlerWedge(const trough::TroughSection& geometry,
                                       const WedgeMaterial& material, double gravity)
    : geometry_(geometry), material_(material), gravity_(gravity)
{
  // β = 90° is a vertical retaining wall: Coulomb's classical case.
  if (!(geometry.wing_angle > 0.0 && geometry.wing_angle <= pi / 2))
    throw std::invalid_argument("wing angle must lie in (0, 90] deg");
  if (!(material.internal_friction_angle > 0.0 && material.internal_friction_angle < pi / 2))
    throw std::invalid_argument("internal friction angle must lie in (0, 90) deg");
  if (!(material.wall_friction_angle >= 0.0 && material.wall_friction_angle < pi / 2))
    throw std::invalid_argument("wall friction angle must lie in [0, 90) deg");
  if (geometry.surcharge_angle < 0.0 || geometry.surcharge_angle >= pi / 2)
    throw std::invalid_argument("surcharge angle must lie in [0, 90) deg");
  if (!(geometry.loaded_wing_length > 0.0) || !(geometry.half_width() > 0.0))
    throw std::invalid_argument("loaded wing length and half width must be positive");
  if (!(material.bulk_density > 0.0) || !(gravity > 0.0))
    throw std::invalid_argument("bulk density and gravity must be positive");
}

// Trial wedge O (junction), E (material edge on the wing), P (slip plane meets
// free surface).  Triangle OEP has angles 180°-β-θ at O and β+λ at E, so by the
// sine rule |OP| = L sin(β+λ)/sin(θ-λ) and the weight per metre is
//   W = ½ ρ g L² sin(β+λ) sin(β+θ) / sin(θ-λ).
// The force polygon W + Q + R = 0 with Q at φ_w to the wing normal and R at φ_i
// to the slip-plane normal gives
//   Q = W sin(θ-φ_i) / sin(θ+β-φ_i-φ_w)          (active; φ → -φ for passive).
double KrauseHettlerWedge::trial_thrust(EarthPressureState state, double theta) const
{
  const double s = friction_sign(state);
  const double beta = geometry_.wing_angle, lambda = geometry_.surcharge_angle;
  const double phi_i = s * material_.internal_friction_angle;
  const double phi_w = s * material_.wall_friction_angle;
  const double L = geometry_.loaded_wing_length;
  const double weight = 0.5 * material_.bulk_density * gravity_ * L * L * std::sin(beta + lambda) *
                        std::sin(beta + theta) / std::sin(theta - lambda);
  return weight * std::sin(theta - phi_i) / std::sin(theta + beta - phi_i - phi_w);
}

SlipAngleRange KrauseHettlerWedge::admissible_slip_angles(EarthPressureState state) const
{
  const double beta = geometry_.wing_angle, lambda = geometry_.surcharge_angle;
  const double phi_i = material_.internal_friction_angle, phi_w = material_.wall_friction_angle;
  if (state == EarthPressureState::active) {
    if (lambda >= phi_i)
      throw NoWedgeError("no active wedge: the surcharge angle must be below the internal "
                         "friction angle, or the free surface itself slides (" +
                         describe(material_, geometry_) + ")");
    if (beta <= phi_w)
      throw NoWedgeError("no active wedge: the wing angle must exceed the wall friction angle, "
                         "or the material rests on the wing without a slip plane (" +
                         describe(material_, geometry_) + ")");
    // θ > φ_i for positive thrust; θ < 180°-β for positive wedge area.
    return {phi_i, pi - beta};
  }
  // θ > λ for the slip plane to meet the free surface; the force polygon
  // closes only while θ + β + φ_i + φ_w < 180°.
  const SlipAngleRange range{lambda, pi - beta - phi_i - phi_w};
  if (range.upper <= range.lower)
    throw NoWedgeError("no passive wedge: it needs wing angle + internal friction angle + wall "
                       "friction angle + surcharge angle < 180 deg (" +
                       describe(material_, geometry_) + ")");
  return range;
}

// Stationarity d ln Q / dθ = 0 reduces (docs/theory.md) to
//   A cos 2θ − B sin 2θ = −sin(φ_w + λ),
// with s1 = sin(β−φ_w), s2 = sin(β+λ), a1 = β−λ, a2 = β−2φ_i−φ_w and
//   A = s1 cos a1 − s2 cos a2,  B = s1 sin a1 − s2 sin a2,
// i.e. cos(2θ + ψ) = −sin(φ_w+λ)/√(A²+B²), ψ = atan2(B, A).
WedgeSolution KrauseHettlerWedge::solve_closed_form(EarthPressureState state) const
{
  const SlipAngleRange range = admissible_slip_angles(state);
  const double s = friction_sign(state);
  const double beta = geometry_.wing_angle, lambda = geometry_.surcharge_angle;
  const double phi_i = s * material_.internal_friction_angle;
  const double phi_w = s * material_.wall_friction_angle;

  const double s1 = std::sin(beta - phi_w), s2 = std::sin(beta + lambda);
  const double a1 = beta - lambda, a2 = beta - 2.0 * phi_i - phi_w;
  const double A = s1 * std::cos(a1) - s2 * std::cos(a2);
  const double B = s1 * std::sin(a1) - s2 * std::sin(a2);
  const double ratio = -std::sin(phi_w + lambda) / std::hypot(A, B);
  if (std::abs(ratio) > 1.0)
    throw NoWedgeError("no " + to_string(state) +
                       " wedge: the thrust has no stationary slip "
                       "angle (" +
                       describe(material_, geometry_) + ")");
  const double psi = std::atan2(B, A);
  const double gamma = std::acos(ratio);

  // Roots 2θ = ±γ − ψ + 2πk; keep those inside the admissible range and take
  // the extreme one (a maximum for active, a minimum for passive).
  bool found = false;
  double best_theta = 0.0, best_thrust = 0.0;
  for (const double two_theta : {gamma - psi, -gamma - psi})
    for (int k = -2; k <= 2; ++k) {
      const double theta = 0.5 * (two_theta + 2.0 * pi * k);
      if (theta <= range.lower || theta >= range.upper)
        continue;
      const double q = trial_thrust(state, theta);
      const bool better = state == EarthPressureState::active ? q > best_thrust : q < best_thrust;
      if (!found || better) {
        found = true;
        best_theta = theta;
        best_thrust = q;
      }
    }
  if (!found)
    throw NoWedgeError("no " + to_string(state) +
                       " wedge: no stationary slip angle inside the "
                       "admissible range (" +
                       describe(material_, geometry_) + ")");
  return make_solution(state, best_theta);
}

WedgeSolution KrauseHettlerWedge::solve_numerically(EarthPressureState state) const
{
  const SlipAngleRange range = admissible_slip_angles(state);
  // Objective to minimise: −Q for active, +Q for passive.
  const double sign = state == EarthPressureState::active ? -1.0 : 1.0;
  const auto objective = [&](double theta) { return sign * trial_thrust(state, theta); };

  // A grid finds the global extremum's bracket even if Q is not unimodal;
  // golden-section search then refines it.  Grid points avoid the range ends,
  // where Q is 0/0 (active) or singular (passive).
  constexpr int n = 2000;
  const double h = (range.upper - range.lower) / n;
  int best = 0;
  double best_value = objective(range.lower + 0.5 * h);
  for (int k = 1; k < n; ++k) {
    const double value = objective(range.lower + (k + 0.5) * h);
    if (value < best_value) {
      best_value = value;
      best = k;
    }
  }
  double a = range.lower + std::max(0.5, best - 0.5) * h;
  double b = range.lower + std::min(n - 0.5, best + 1.5) * h;
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - golden * (b - a), d = a + golden * (b - a);
  double fc = objective(c), fd = objective(d);
  while (b - a > 1e-13) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - golden * (b - a);
      fc = objective(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + golden * (b - a);
      fd = objective(d);
    }
  }
  return make_solution(state, 0.5 * (a + b));
}

WedgeSolution KrauseHettlerWedge::make_solution(EarthPressureState state, double theta) const
{
  const double beta = geometry_.wing_angle, lambda = geometry_.surcharge_angle;
  const double L = geometry_.loaded_wing_length;
  const double slip_length = L * std::sin(beta + lambda) / std::sin(theta - lambda);
  const double reach = slip_length * std::cos(theta);
  if (reach > geometry_.half_width()) {
    std::ostringstream s;
    s << "no " << to_string(state)
      << " wedge on the belt: the critical slip plane (theta = " << degrees(theta)
      << " deg) meets the free surface " << reach
      << " m from the idler junction, beyond the half width of " << geometry_.half_width() << " m";
    throw NoWedgeError(s.str());
  }
  const double weight =
      0.5 * material_.bulk_density * gravity_ * L * slip_length * std::sin(beta + theta);
  return {state, theta, trial_thrust(state, theta), weight, reach};
}

PadNormalLoad pad_normal_load(double thrust, double wall_friction_angle, double pad_length,
                              double loaded_wing_length)
{
  const double force = thrust * pad_length * std::cos(wall_friction_angle);
  return {force, force / (pad_length * loaded_wing_length)};
}

std::string to_string(EarthPressureState state)
{
  return state == EarthPressureState::active ? "active" : "passive";
}

} // namespace beltsim::theory
