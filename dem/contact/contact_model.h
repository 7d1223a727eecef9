#pragma once

#include "dem/materials/material_table.h"

#include <memory>

namespace beltsim::dem {

enum class ContactModelKind
{
  hertz_mindlin,
  linear_spring_dashpot
};

// Per-material-pair constants, computed once before a run.
struct PairCoefficients
{
  double youngs_eff = 0.0; // E* = 1 / ((1 - nu1^2)/E1 + (1 - nu2^2)/E2)
  double shear_eff = 0.0;  // G* = 1 / (2(2 - nu1)(1 + nu1)/E1 + 2(2 - nu2)(1 + nu2)/E2)
  double kn = 0.0;         // linear model
  double kt = 0.0;         // linear model
  double beta = 0.0;       // damping ratio (negative), see restitution.h
  double damping_n = 0.0;  // Hertz: -2 sqrt(5/6) beta sqrt(2 E*)
  double damping_t = 0.0;  // Hertz: -2 sqrt(5/6) beta sqrt(8 G*)
  double friction = 0.0;
  double rolling_friction = 0.0;
  double rolling_damping = 0.0;
  double cohesion = 0.0;
};

// Stiffness and damping of a contact at its current overlap.
struct ContactStiffness
{
  double kn;      // secant normal stiffness: elastic normal force = kn * overlap
  double gamma_n; // normal damping coefficient: damping force = -gamma_n * v_n
  double kt;      // tangential spring stiffness
  double gamma_t; // tangential damping coefficient
};

// A normal/tangential contact law.  Implementations are final so that the force loop, which is
// instantiated per concrete model, inlines stiffness().
class ContactModel
{
public:
  virtual ~ContactModel() = default;
  virtual ContactModelKind kind() const = 0;
  virtual PairCoefficients coefficients(const Material& a, const Material& b,
                                        const PairProperties& p) const = 0;
  virtual ContactStiffness stiffness(const PairCoefficients& c, double overlap, double r_eff,
                                     double m_eff) const = 0;
  // Elastic energy stored in the normal spring at `overlap`.
  virtual double elastic_energy(const PairCoefficients& c, double overlap, double r_eff) const = 0;
  // Largest stable time step scale for a particle of material `a` with radius r and mass m in
  // contact with pair coefficients c: the Rayleigh time (Hertz) or the contact period (linear).
  virtual double critical_time(const Material& a, const PairCoefficients& c, double r,
                               double m) const = 0;
};

std::unique_ptr<ContactModel> make_contact_model(ContactModelKind kind);

// The coefficients every model shares: damping ratio from the restitution, friction, rolling
// resistance and cohesion.
PairCoefficients interaction_coefficients(const PairProperties& p);

} // namespace beltsim::dem
