// Verification of the belt span against closed-form solutions (issue 4,
// tests 1-4).  Meshes are the coarsest that meet the stated tolerances.
#include "fem/belt_span.h"

#include <cmath>
#include <gtest/gtest.h>

namespace beltsim::fem {
namespace {

constexpr double g = 9.81;

// Flat belt of negligible bending stiffness: E_long = 0.5 MPa and G = 0.2 MPa
// put the bending length sqrt(D / (T / B)) below 2 mm, so the sag deviates
// from the string by about 4 sqrt(D B / T) / a < 0.7 % for T >= 5 kN.  E_trans
// stays at 50 MPa so the belt is not crushed on the idler line; nu = 0.05
// keeps that strongly orthotropic material positive definite.
BeltSpanParameters flat_string_belt(double tension)
{
  BeltSpanParameters p;
  p.trough.wing_angle = 0;
  p.material.longitudinal_modulus = 0.5e6;
  p.material.shear_modulus = 0.2e6;
  p.material.poisson_ratio = 0.05;
  p.operation = {tension, 0.0};
  p.mesh = {20, 2, 2};
  p.load.line_load = 500;
  return p;
}

double line_weight(const BeltSpanParameters& p)
{
  return p.material.density * g * p.material.thickness * p.trough.belt_width();
}

class StringSag : public ::testing::TestWithParam<double>
{
};

// Test 1: a string under uniform load q sags q a^2 / (8 T) at mid-span.
TEST_P(StringSag, MatchesCableFormulaWithinTwoPercent)
{
  const BeltSpanParameters p = flat_string_belt(GetParam());
  const BeltSpan span(p);
  const double q = p.load.line_load + line_weight(p);
  const double expected = q * std::pow(p.trough.length, 2) / (8 * GetParam());
  const double sag = -span.midsurface_displacement(p.trough.length / 2, 0).z();
  EXPECT_NEAR(sag, expected, 0.02 * expected) << "T = " << GetParam();
  // The cable formula holds across the width, too.
  const double edge = -span.midsurface_displacement(p.trough.length / 2, 0.29).z();
  EXPECT_NEAR(edge, expected, 0.02 * expected);
}

INSTANTIATE_TEST_SUITE_P(Tensions, StringSag, ::testing::Values(5e3, 10e3, 20e3));

// Test 2: clamped-clamped Euler-Bernoulli strip, w = q L^4 / (384 E I).
// Isotropic, so that transverse shear (ratio 4 E h^2 / (kappa G L^2) < 0.1 %)
// stays out of the comparison, and nu = 0: with nu = 0.3 the clamped end faces
// block the Poisson contraction and stiffen the solid by 3 % over the beam.
TEST(BeamBending, ClampedStripMatchesEulerBernoulliWithinTwoPercent)
{
  BeltSpanParameters p;
  p.trough.centre_width = 0.06;
  p.trough.wing_length = 0.02;
  p.trough.wing_angle = 0.0;
  p.material.longitudinal_modulus = p.material.transverse_modulus = 450e6;
  p.material.poisson_ratio = 0.0;
  p.material.shear_modulus = 450e6 / 2;
  p.operation = {0.0, 0.0};
  p.supports = SupportModel::clamped_ends;
  p.load = {10.0, 0.0, false};
  p.mesh = {24, 2, 1};
  const BeltSpan span(p);

  const double b = p.trough.belt_width(), h = p.material.thickness, L = p.trough.length;
  const double EI = p.material.longitudinal_modulus * b * h * h * h / 12;
  const double expected = p.load.line_load * std::pow(L, 4) / (384 * EI);
  const double w = -span.midsurface_displacement(L / 2, 0).z();
  EXPECT_NEAR(w, expected, 0.02 * expected);
}

// Test 3: the idler reactions carry the load plus the self-weight.
TEST(Equilibrium, SupportReactionsBalanceLoadAndSelfWeight)
{
  BeltSpanParameters p;
  p.mesh = {10, 4, 3};
  p.load.line_load = 300;
  const BeltSpan span(p);

  const double expected = -(p.load.line_load + line_weight(p)) * p.trough.length;
  const Eigen::Vector3d load = span.total_applied_load();
  EXPECT_NEAR(load.z(), expected, 1e-10 * std::abs(expected));
  const Eigen::Vector3d reaction = span.total_support_reaction();
  EXPECT_NEAR(reaction.z(), -load.z(), 1e-6 * std::abs(load.z()));
  EXPECT_NEAR(reaction.x(), 0, 1e-6 * std::abs(load.z()));
  EXPECT_NEAR(reaction.y(), 0, 1e-6 * std::abs(load.z()));
}

// Test 4: halving the element size changes the mid-span sag by less than 1 %.
TEST(MeshConvergence, HalvingElementSizeChangesSagByLessThanOnePercent)
{
  BeltSpanParameters p;
  p.load.line_load = 300;
  p.mesh = {20, 8, 6};
  const double coarse = -BeltSpan(p).midsurface_displacement(0.6, 0).z();
  p.mesh = {40, 16, 12};
  const double fine = -BeltSpan(p).midsurface_displacement(0.6, 0).z();
  EXPECT_GT(fine, 0);
  EXPECT_NEAR(coarse, fine, 0.01 * fine);
}

TEST(BeltSpan, EffectiveTensionOfTheAxiallyMovingBelt)
{
  BeltSpanParameters p;
  p.mesh = {4, 2, 1};
  p.operation = {10e3, 4.0};
  const BeltSpan span(p);
  const double m_per_length = p.material.density * p.material.thickness * p.trough.belt_width();
  EXPECT_NEAR(span.effective_tension(), 10e3 - m_per_length * 16, 1e-9);
  p.operation = {10.0, 4.0};
  EXPECT_THROW(BeltSpan{p}, std::invalid_argument);
}

} // namespace
} // namespace beltsim::fem
