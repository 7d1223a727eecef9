// Orthotropic elastic law of the belt carcass: the one place to change the
// belt's material model.
#pragma once

#include <array>

namespace beltsim::fem {

// Material axes: 1 = longitudinal (running direction, carries the tension),
// 2 = transverse in the belt plane, 3 = through the thickness.
// Defaults are a 600 mm EP400/3 fabric belt; docs/fem.md gives the sources.
struct BeltMaterial
{
  double thickness = 9.0e-3;             // m, EP400/3 with 5+2 mm covers
  double density = 1156.0;               // kg/m^3, = 10.4 kg/m^2 / 9 mm
  double longitudinal_modulus = 450.0e6; // Pa, belt modulus 4000 N/mm / 9 mm
  double transverse_modulus = 50.0e6;    // Pa, calibration parameter
  double shear_modulus = 19.2e6;         // Pa, E_trans / (2 (1 + nu))
  double poisson_ratio = 0.3;            // nu_12 = nu_13 = nu_23

  double mass_per_area() const { return density * thickness; }
};

// 6x6 stiffness in Voigt order (11, 22, 33, 23, 13, 12), engineering shear strains.
using VoigtMatrix = std::array<std::array<double, 6>, 6>;

// Full fourth-order stiffness C_ijkl, flattened as [((i*3+j)*3+k)*3+l].
using StiffnessTensor = std::array<double, 81>;

// Stiffness in material axes.  E_3 = E_trans, G_12 = G_13 = G_23 = G and one
// Poisson ratio nu_12 = nu_13 = nu_23 = nu: the belt's through-thickness data are
// not published, and a one-element-thick solid only needs them to be plausible.
VoigtMatrix orthotropic_stiffness(const BeltMaterial& material);

// Stiffness in global axes (x along the belt, y across, z up) of a panel whose
// in-plane transverse direction is (0, tangent_y, tangent_z): material axis 1
// is x, axis 2 the panel tangent, axis 3 the panel normal.
StiffnessTensor stiffness_in_panel(const BeltMaterial& material, double tangent_y,
                                   double tangent_z);

} // namespace beltsim::fem
