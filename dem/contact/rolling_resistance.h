#pragma once

#include "dem/contact/contact_model.h"
#include "dem/contact/tangential_spring.h"
#include "dem/core/vec3.h"

#include <cmath>
#include <memory>
#include <stdexcept>

namespace beltsim::dem {

enum class RollingModelKind
{
  none,
  epsd,           // elastic-plastic spring-dashpot, type C (Ai et al. 2011)
  epsd2,          // LIGGGHTS epsd2: spring k_r = k_t R*^2, no damper
  constant_torque // constant directional torque, type A
};

// What a rolling-resistance law sees of one contact (V: see tangential_spring.h).
template <class V>
struct BasicRollingInput
{
  V n;                 // contact normal
  V omega_rel;         // omega_i - omega_j (partner spin 0 for walls)
  double normal_force; // elastic + damping normal force
  double kn;           // normal stiffness of the contact law at this overlap
  double r_eff;        // R*
  double inertia_eff;  // effective rolling inertia for the damper
  double dt;
  double kt = 0.0; // tangential stiffness of the contact law at this overlap (epsd2)
};
using RollingInput = BasicRollingInput<Vec3>;

// Rolling resistance: returns the torque on particle i (the partner gets the opposite).  Each law
// also has a template compute_torque() for any vector type, which the force loops call.
class RollingResistance
{
public:
  virtual ~RollingResistance() = default;
  virtual RollingModelKind kind() const = 0;
  // `history` is the stored spring torque of the contact (EPSD only).
  virtual Vec3 torque(const PairCoefficients& c, const RollingInput& in, Vec3& history) const = 0;
};

// Implements the virtual torque() of a law through its compute_torque() (CRTP).
template <class Law, RollingModelKind Kind>
class RollingLaw : public RollingResistance
{
public:
  RollingModelKind kind() const override { return Kind; }
  Vec3 torque(const PairCoefficients& c, const RollingInput& in, Vec3& history) const override
  {
    return static_cast<const Law&>(*this).compute_torque(c, in, history);
  }
};

template <class V>
inline V rolling_velocity(const BasicRollingInput<V>& in)
{
  // Only the rolling part of the relative spin; twisting about n is not resisted.
  return in.omega_rel - in.omega_rel.dot(in.n) * in.n;
}

// EPSD type C (Ai, Chen, Rotter & Ooi 2011, Eqs. 11-17; Wensrich & Katterfeld 2012):
//   k_r = 2.25 kn mu_r^2 R*^2,   M_k^{t+dt} = M_k^t - k_r omega_r dt,   |M_k| <= mu_r |F_n| R*,
//   M_d = -eta_r 2 sqrt(I_r k_r) omega_r while the spring is below its limit.
class Epsd final : public RollingLaw<Epsd, RollingModelKind::epsd>
{
public:
  template <class V>
  V compute_torque(const PairCoefficients& c, const BasicRollingInput<V>& in, V& history) const
  {
    const double mu_r = c.rolling_friction;
    const V w = rolling_velocity(in);
    const double kr = 2.25 * in.kn * mu_r * mu_r * in.r_eff * in.r_eff;
    rotate_into_tangent_plane(history, in.n);
    history -= kr * in.dt * w;
    const Cap cap = coulomb_cap(history.squaredNorm(), mu_r * std::abs(in.normal_force) * in.r_eff);
    history *= cap.scale;
    // Fully mobilised: the damper is off.
    const double cr = cap.capped ? 0.0 : c.rolling_damping * 2.0 * std::sqrt(in.inertia_eff * kr);
    return history - cr * w;
  }
};

// LIGGGHTS 3.8 `rolling_friction epsd2` (rolling_model_epsd2.h): the same elastic-plastic spring
// as type C but with k_r = k_t R*^2 (k_t the tangential stiffness, 8 G* sqrt(R* d) for Hertz)
// and no damper.  At mu_r = 0.3 this spring is about six times stiffer than type C's.
class Epsd2 final : public RollingLaw<Epsd2, RollingModelKind::epsd2>
{
public:
  template <class V>
  V compute_torque(const PairCoefficients& c, const BasicRollingInput<V>& in, V& history) const
  {
    const V w = rolling_velocity(in);
    const double kr = in.kt * in.r_eff * in.r_eff;
    rotate_into_tangent_plane(history, in.n);
    history -= kr * in.dt * w;
    history *= coulomb_cap(history.squaredNorm(),
                           c.rolling_friction * std::abs(in.normal_force) * in.r_eff)
                   .scale;
    return history;
  }
};

// Constant directional torque M = -mu_r |F_n| R* omega_r / |omega_r| (type A, Ai et al. 2011).
class ConstantTorque final : public RollingLaw<ConstantTorque, RollingModelKind::constant_torque>
{
public:
  template <class V>
  V compute_torque(const PairCoefficients& c, const BasicRollingInput<V>& in, V&) const
  {
    const V w = rolling_velocity(in);
    const double wn = w.norm();
    const double scale = wn > 0.0 ? c.rolling_friction * std::abs(in.normal_force) * in.r_eff /
                                        std::max(wn, tiny_positive)
                                  : 0.0;
    return -scale * w;
  }
};

// Returns nullptr for RollingModelKind::none.
std::unique_ptr<RollingResistance> make_rolling_resistance(RollingModelKind kind);

// The "no rolling resistance" law of visit_rolling_resistance.
struct NoRollingResistance
{
};

// Calls f(law) with the concrete law type (NoRollingResistance for nullptr), so that templated
// force loops inline it.
template <class F>
decltype(auto) visit_rolling_resistance(const RollingResistance* law, F&& f)
{
  if (!law)
    return f(NoRollingResistance{});
  switch (law->kind()) {
  case RollingModelKind::epsd:
    return f(static_cast<const Epsd&>(*law));
  case RollingModelKind::epsd2:
    return f(static_cast<const Epsd2&>(*law));
  case RollingModelKind::constant_torque:
    return f(static_cast<const ConstantTorque&>(*law));
  case RollingModelKind::none:
    break;
  }
  throw std::invalid_argument("unknown rolling resistance model");
}

} // namespace beltsim::dem
