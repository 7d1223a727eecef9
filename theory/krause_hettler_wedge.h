#pragma once
// Krause & Hettler's Coulomb wedge for the bulk solid on one wing of a troughed
// belt: the wing (the "wall"), the free surface at the surcharge angle and a
// plane slip surface through the idler junction bound a triangular wedge whose
// force polygon (weight, slip-plane reaction, wing reaction) gives the thrust
// on the wing.  Active: thrust maximised over the slip angle; passive: thrust
// minimised with both friction directions reversed.  See docs/theory.md.

#include "trough/trough_section.h"

#include <stdexcept>
#include <string>

namespace beltsim::theory {

/// Bulk solid.  Angles in radians, density in kg/m³.  The wing (β, L) and the free surface (λ)
/// come from the trough::TroughSection; the slip plane must meet the free surface within its
/// half_width() of the junction.
struct WedgeMaterial
{
  double internal_friction_angle; ///< φ_i
  double wall_friction_angle;     ///< φ_w (bulk solid on belt)
  double bulk_density;            ///< ρ_b
};

enum class EarthPressureState
{
  active,
  passive
};

/// Thrown when no wedge exists for the given angles, or when the critical
/// slip plane misses the free surface inside the half-width.
class NoWedgeError : public std::invalid_argument
{
public:
  using std::invalid_argument::invalid_argument;
};

struct WedgeSolution
{
  EarthPressureState state;
  double slip_angle;    ///< θ [rad] to the horizontal
  double thrust;        ///< resultant wing reaction per metre of belt [N/m]
  double weight;        ///< wedge weight per metre [N/m]
  double surface_reach; ///< horizontal distance junction → slip/free surface meeting point [m]
};

/// Open interval of slip angles over which a trial wedge is admissible.
struct SlipAngleRange
{
  double lower;
  double upper;
};

class KrauseHettlerWedge
{
public:
  KrauseHettlerWedge(const trough::TroughSection& section, const WedgeMaterial& material,
                     double gravity = 9.81);

  /// Thrust on the wing of the trial wedge with slip angle θ [N/m].
  double trial_thrust(EarthPressureState state, double slip_angle) const;

  /// Slip angles for which the trial wedge has positive weight and a
  /// positive thrust denominator.  Throws NoWedgeError if the range is empty.
  SlipAngleRange admissible_slip_angles(EarthPressureState state) const;

  /// Critical wedge from the closed-form stationarity condition (docs/theory.md).
  WedgeSolution solve_closed_form(EarthPressureState state) const;

  /// Critical wedge by bracketing on a grid and golden-section refinement.
  WedgeSolution solve_numerically(EarthPressureState state) const;

private:
  WedgeSolution make_solution(EarthPressureState state, double slip_angle) const;

  trough::TroughSection geometry_;
  WedgeMaterial material_;
  double gravity_;
};

/// Normal load on a pressure pad as defined under the paper's Table 3:
/// normal force = thrust × pad length × cos φ_w, and normal pressure =
/// normal force / (pad length × loaded wing length).
struct PadNormalLoad
{
  double normal_force;    ///< [N]
  double normal_pressure; ///< [Pa]
};
PadNormalLoad pad_normal_load(double thrust, double wall_friction_angle, double pad_length,
                              double loaded_wing_length);

std::string to_string(EarthPressureState state);

} // namespace beltsim::theory
