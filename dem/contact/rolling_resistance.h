#pragma once

#include "dem/contact/contact_model.h"
#include "dem/core/vec3.h"

#include <memory>

namespace beltsim::dem {

enum class RollingModelKind
{
  none,
  epsd,           // elastic-plastic spring-dashpot, type C (Ai et al. 2011)
  epsd2,          // LIGGGHTS epsd2: spring k_r = k_t R*^2, no damper
  constant_torque // constant directional torque, type A
};

// What a rolling-resistance law sees of one contact.
struct RollingInput
{
  Vec3 n;              // contact normal
  Vec3 omega_rel;      // omega_i - omega_j (partner spin 0 for walls)
  double normal_force; // elastic + damping normal force
  double kn;           // normal stiffness of the contact law at this overlap
  double r_eff;        // R*
  double inertia_eff;  // effective rolling inertia for the damper
  double dt;
  double kt = 0.0; // tangential stiffness of the contact law at this overlap (epsd2)
};

// Rolling resistance: returns the torque on particle i (the partner gets the opposite).
class RollingResistance
{
public:
  virtual ~RollingResistance() = default;
  virtual RollingModelKind kind() const = 0;
  // `history` is the stored spring torque of the contact (EPSD only).
  virtual Vec3 torque(const PairCoefficients& c, const RollingInput& in, Vec3& history) const = 0;
};

// Returns nullptr for RollingModelKind::none.
std::unique_ptr<RollingResistance> make_rolling_resistance(RollingModelKind kind);

} // namespace beltsim::dem
