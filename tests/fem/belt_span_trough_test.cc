// The troughed belt under the Krause-Hettler active wing pressure (issue 4,
// test 5) and the unilateral idler contact.
#include "fem/belt_span.h"
#include "theory/krause_hettler_wedge.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace beltsim::fem {
namespace {

constexpr double degree = M_PI / 180;

// Krause-Hettler active normal pressure for river sand on the rig trough, as
// cases/theory_river_sand.prm computes it (622 Pa, the paper's Table 3).  The
// FE load spreads it over the whole wing, not only the 0.13 m the sand wets.
double krause_hettler_active_pressure()
{
  using namespace theory;
  TroughSection rig; // 35 deg, L = 0.13 m, half width 0.3 m
  rig.surcharge_angle = 15 * degree;
  const KrauseHettlerWedge wedge(rig, {46 * degree, 26 * degree, 1590});
  const double thrust = wedge.solve_closed_form(EarthPressureState::active).thrust;
  return pad_normal_load(thrust, 26 * degree, 0.055, 0.13).normal_pressure;
}

BeltSpanParameters wing_loaded_belt()
{
  BeltSpanParameters p;
  p.mesh = {10, 4, 3};
  p.load.wing_pressure = krause_hettler_active_pressure();
  return p;
}

double peak_rotation(const BeltSpanParameters& p)
{
  const BeltProfiles profiles = BeltSpan(p).profiles(13);
  return *std::max_element(profiles.wing_rotation.begin(), profiles.wing_rotation.end());
}

TEST(TroughedBelt, WingsOpenOutwardBetweenIdlersAndCloseOnThem)
{
  EXPECT_NEAR(krause_hettler_active_pressure(), 622, 1);
  const BeltProfiles profiles = BeltSpan(wing_loaded_belt()).profiles(13);
  const auto peak = std::max_element(profiles.wing_rotation.begin(), profiles.wing_rotation.end());
  // Outward (trough opens) by a visible amount: degrees, not round-off.
  EXPECT_GT(*peak, 0.5 * degree);
  // Largest near mid-span.
  const double x_peak = profiles.x[peak - profiles.wing_rotation.begin()];
  EXPECT_NEAR(x_peak, 0.6, 0.1);
  // The rolls force the trough closed: rotation at the idlers below 1 % of the peak.
  EXPECT_LT(std::abs(profiles.wing_rotation.front()), 0.01 * *peak);
  EXPECT_LT(std::abs(profiles.wing_rotation.back()), 0.01 * *peak);
  for (double r : profiles.wing_rotation)
    EXPECT_GT(r, -0.01 * *peak);
}

TEST(TroughedBelt, WingRotationGrowsAsTensionFalls)
{
  BeltSpanParameters p = wing_loaded_belt();
  p.operation.tension = 20e3;
  const double high = peak_rotation(p);
  p.operation.tension = 10e3;
  const double mid = peak_rotation(p);
  p.operation.tension = 5e3;
  const double low = peak_rotation(p);
  EXPECT_GT(mid, 1.2 * high);
  EXPECT_GT(low, 1.2 * mid);
}

BeltSpanParameters with_transverse_modulus(double modulus)
{
  BeltSpanParameters p = wing_loaded_belt();
  p.material.transverse_modulus = modulus;
  p.material.shear_modulus = modulus / 2.6;
  return p;
}

// While the belt is stiff enough across to carry the wing as a plate turning
// about the fold, a softer belt lets the wing turn further.  The bending
// length l = (D a^2 / (pi^2 sigma0 h))^(1/4), D = E_trans h^3 / (12 (1 - nu^2)),
// is 0.65 w at 400 MPa and 0.46 w at 100 MPa (w the wing width): the plate range.
TEST(TroughedBelt, WingRotationGrowsAsTransverseModulusFallsWhileTheWingActsAsAPlate)
{
  double stiffer = peak_rotation(with_transverse_modulus(400e6));
  for (const double modulus : {200e6, 100e6}) {
    const double softer = peak_rotation(with_transverse_modulus(modulus));
    EXPECT_GT(softer, 1.05 * stiffer) << "E_trans = " << modulus;
    stiffer = softer;
  }
}

// Below the plate range (l < 0.4 w from 50 MPa down) the wing bends instead of
// turning: it keeps turning further at the fold, but its outer part flattens
// towards independent longitudinal strings, each deflected by its own load, so
// the chord fold -> edge, the trough opening, turns less again (docs/fem.md).
TEST(TroughedBelt, BelowThePlateRangeTheWingBendsInsteadOfTurning)
{
  const TroughCrossSection section(TroughSection{}, BeltMaterial{}.thickness);
  const double c = section.fold_s(), e = section.edge_s(), piece = 0.05 * (e - c);
  double fold_slope = 0, edge_slope = 0, opening = 0;
  for (const double modulus : {400e6, 50e6, 10e6, 2e6}) {
    const BeltSpan span(with_transverse_modulus(modulus));
    const double x = span.parameters().trough.length / 2;
    const double fold = span.chord_rotation(x, c, c + piece);
    const double edge = span.chord_rotation(x, e - piece, e);
    const double whole = span.chord_rotation(x, c, e);
    if (modulus < 400e6) {
      EXPECT_GT(fold, 1.2 * fold_slope) << "E_trans = " << modulus;
      if (modulus < 50e6) {
        EXPECT_LT(edge, edge_slope - 0.5 * degree) << "E_trans = " << modulus;
        EXPECT_LT(whole, 0.9 * opening) << "E_trans = " << modulus;
      }
    }
    fold_slope = fold;
    edge_slope = edge;
    opening = whole;
  }
}

// An upward pull on both wing edges at the idler would need the wing rolls to
// hold the belt down: the unilateral model lets it lift off, the bilateral not.
TEST(IdlerContact, UnilateralRollsReleaseTheLiftedWingEdge)
{
  BeltSpanParameters p;
  p.mesh = {10, 4, 3};
  p.surface.spacing = 0.02;
  p.contact = ContactModel::bilateral;
  BeltSpan bilateral(p);
  p.contact = ContactModel::unilateral;
  BeltSpan unilateral(p);

  const BeltSurface& surface = unilateral.surface();
  BeltLoads loads{std::vector<Eigen::Vector3d>(surface.n_vertices(), Eigen::Vector3d::Zero())};
  for (std::size_t i : {std::size_t{0}, surface.n_along - 1})
    for (std::size_t j : {std::size_t{0}, surface.n_across - 1})
      loads.forces[i * surface.n_across + j] = Eigen::Vector3d(0, 0, 10.0);
  const std::size_t all_contacts = bilateral.n_active_contacts();
  bilateral.solve(loads);
  unilateral.solve(loads);
  EXPECT_EQ(bilateral.n_active_contacts(), all_contacts);
  EXPECT_LT(unilateral.n_active_contacts(), all_contacts);

  // The lifted edge moves away from its roll, and equilibrium still holds.
  const Eigen::Vector3d edge = unilateral.surface().positions[surface.n_across - 1];
  const Eigen::Vector3d edge_bilateral = bilateral.surface().positions[surface.n_across - 1];
  EXPECT_GT(edge.z() - edge_bilateral.z(), 1e-6);
  const Eigen::Vector3d load = unilateral.total_applied_load();
  EXPECT_NEAR((unilateral.total_support_reaction() + load).norm(), 0, 1e-6 * load.norm());
}

} // namespace
} // namespace beltsim::fem
