// Krause–Hettler wedge against Coulomb's classical retaining-wall solution and
// against the reference paper's Tables 1 and 3.
#include "theory/krause_hettler_wedge.h"
#include "theory/wedge_pad_pressures.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace beltsim::theory;

namespace {

constexpr double deg = std::numbers::pi / 180.0;
constexpr double g = 9.81;

struct PaperMaterial
{
  const char* name;
  double phi_w, phi_i, lambda, bulk_density; // Table 1; densities from cases/materials
  double theta_p, theta_a;                   // Table 1 [deg]
  double active_force, active_normal, active_pressure_kPa;    // Table 3
  double passive_force, passive_normal, passive_pressure_kPa; // Table 3
};

const PaperMaterial paper[] = {
    {"river sand", 26, 46, 15, 1590, 42, 65, 90.0, 4.5, 0.6, 420.5, 20.8, 2.9},
    {"gravel", 32, 45, 13, 1640, 38, 56, 116.9, 5.5, 0.8, 453.8, 21.2, 3.0},
    {"magnetite", 30, 57, 23, 2070, 40, 70, 139.9, 6.7, 0.9, 1544.2, 73.6, 10.3},
};

// One wing with the material edge at its top, in a trough of the given half width.
beltsim::trough::TroughSection wing(double beta, double loaded_length, double half_width,
                                    double surcharge_angle)
{
  return {.centre_width = 2 * (half_width - loaded_length),
          .wing_length = loaded_length,
          .wing_angle = beta,
          .loaded_wing_length = loaded_length,
          .surcharge_angle = surcharge_angle};
}

// The rig's trough (the TroughSection defaults: 35 deg, L = 0.13 m, half width 0.3 m).
KrauseHettlerWedge rig_wedge(const PaperMaterial& m)
{
  beltsim::trough::TroughSection rig;
  rig.surcharge_angle = m.lambda * deg;
  return KrauseHettlerWedge(rig, {m.phi_i * deg, m.phi_w * deg, m.bulk_density});
}

// Table 3 prints rounded numbers, so compare within 2% of the printed value
// plus half a unit of its last printed digit (`resolution`).
void expect_matches_table(double computed, double printed, double resolution, const char* what)
{
  EXPECT_NEAR(computed, printed, 0.02 * printed + 0.5 * resolution) << what;
}

} // namespace

TEST(KrauseHettlerWedge, VerticalSmoothWallGivesRankine)
{
  // β = 90°, λ = 0, φ_w = 0: K_a = tan²(45° − φ/2) at θ = 45° + φ/2, and
  // K_p = tan²(45° + φ/2) at θ = 45° − φ/2.
  const double phi = 35 * deg, H = 2.0, rho = 1800;
  const KrauseHettlerWedge wedge(wing(90 * deg, H, 100.0, 0.0), {phi, 0.0, rho});
  const double weight_scale = 0.5 * rho * g * H * H;
  for (const auto& solution : {wedge.solve_closed_form(EarthPressureState::active),
                               wedge.solve_numerically(EarthPressureState::active)}) {
    EXPECT_NEAR(solution.slip_angle, 45 * deg + phi / 2, 1e-9);
    EXPECT_NEAR(solution.thrust / weight_scale, std::pow(std::tan(45 * deg - phi / 2), 2), 1e-9);
  }
  for (const auto& solution : {wedge.solve_closed_form(EarthPressureState::passive),
                               wedge.solve_numerically(EarthPressureState::passive)}) {
    EXPECT_NEAR(solution.slip_angle, 45 * deg - phi / 2, 1e-9);
    EXPECT_NEAR(solution.thrust / weight_scale, std::pow(std::tan(45 * deg + phi / 2), 2), 1e-9);
  }
}

TEST(KrauseHettlerWedge, VerticalRoughWallGivesCoulomb)
{
  // Coulomb (1776) for a vertical wall, horizontal fill and wall friction δ:
  // K = cos²φ / (cos δ (1 ± √(sin(φ+δ) sin φ / cos δ))²), − for passive.
  const double phi = 30 * deg, delta = 20 * deg, H = 1.5, rho = 1600;
  const KrauseHettlerWedge wedge(wing(90 * deg, H, 100.0, 0.0), {phi, delta, rho});
  const double root = std::sqrt(std::sin(phi + delta) * std::sin(phi) / std::cos(delta));
  const double k_active = std::pow(std::cos(phi), 2) / (std::cos(delta) * std::pow(1 + root, 2));
  const double k_passive = std::pow(std::cos(phi), 2) / (std::cos(delta) * std::pow(1 - root, 2));
  const double weight_scale = 0.5 * rho * g * H * H;
  EXPECT_NEAR(wedge.solve_closed_form(EarthPressureState::active).thrust / weight_scale, k_active,
              1e-9);
  EXPECT_NEAR(wedge.solve_closed_form(EarthPressureState::passive).thrust / weight_scale, k_passive,
              1e-9);
}

TEST(KrauseHettlerWedge, ReproducesTable1SlipAnglesWithinOneDegree)
{
  for (const auto& m : paper) {
    const auto wedge = rig_wedge(m);
    EXPECT_NEAR(wedge.solve_closed_form(EarthPressureState::active).slip_angle / deg, m.theta_a,
                1.0)
        << m.name;
    EXPECT_NEAR(wedge.solve_closed_form(EarthPressureState::passive).slip_angle / deg, m.theta_p,
                1.0)
        << m.name;
  }
}

TEST(KrauseHettlerWedge, ReproducesTable3ForcesAndPressures)
{
  for (const auto& m : paper) {
    SCOPED_TRACE(m.name);
    const auto wedge = rig_wedge(m);
    const auto active = wedge.solve_closed_form(EarthPressureState::active);
    const auto passive = wedge.solve_closed_form(EarthPressureState::passive);
    const auto active_pad = pad_normal_load(active.thrust, m.phi_w * deg, 0.055, 0.13);
    const auto passive_pad = pad_normal_load(passive.thrust, m.phi_w * deg, 0.055, 0.13);
    expect_matches_table(active.thrust, m.active_force, 0.1, "active force [N/m]");
    expect_matches_table(active_pad.normal_force, m.active_normal, 0.1, "active normal force [N]");
    expect_matches_table(active_pad.normal_pressure / 1e3, m.active_pressure_kPa, 0.1,
                         "active normal pressure [kPa]");
    expect_matches_table(passive.thrust, m.passive_force, 0.1, "passive force [N/m]");
    expect_matches_table(passive_pad.normal_force, m.passive_normal, 0.1,
                         "passive normal force [N]");
    expect_matches_table(passive_pad.normal_pressure / 1e3, m.passive_pressure_kPa, 0.1,
                         "passive normal pressure [kPa]");
  }
}

TEST(KrauseHettlerWedge, ClosedFormIsTheExtremumOfTheTrialWedge)
{
  // The trial thrust just either side of the critical angle must be lower
  // (active maximum) or higher (passive minimum).
  const auto wedge = rig_wedge(paper[0]);
  const double eps = 0.5 * deg;
  const auto a = wedge.solve_closed_form(EarthPressureState::active);
  EXPECT_GT(a.thrust, wedge.trial_thrust(EarthPressureState::active, a.slip_angle - eps));
  EXPECT_GT(a.thrust, wedge.trial_thrust(EarthPressureState::active, a.slip_angle + eps));
  const auto p = wedge.solve_closed_form(EarthPressureState::passive);
  EXPECT_LT(p.thrust, wedge.trial_thrust(EarthPressureState::passive, p.slip_angle - eps));
  EXPECT_LT(p.thrust, wedge.trial_thrust(EarthPressureState::passive, p.slip_angle + eps));
}

TEST(KrauseHettlerWedge, ClosedFormAgreesWithNumericalOverSweep)
{
  int compared = 0, without_wedge = 0;
  for (double beta = 25; beta <= 45; beta += 5)
    for (double phi_i = 35; phi_i <= 60; phi_i += 5)
      for (double phi_w = 15; phi_w <= 35; phi_w += 5)
        for (double lambda = 5; lambda <= 25; lambda += 5)
          for (const auto state : {EarthPressureState::active, EarthPressureState::passive}) {
            const KrauseHettlerWedge wedge(wing(beta * deg, 0.13, 10.0, lambda * deg),
                                           {phi_i * deg, phi_w * deg, 1600});
            try {
              const auto closed = wedge.solve_closed_form(state);
              const auto numerical = wedge.solve_numerically(state);
              EXPECT_NEAR(closed.slip_angle / deg, numerical.slip_angle / deg, 0.01)
                  << to_string(state) << " beta=" << beta << " phi_i=" << phi_i
                  << " phi_w=" << phi_w << " lambda=" << lambda;
              EXPECT_NEAR(closed.thrust, numerical.thrust, 1e-9 * closed.thrust);
              ++compared;
            } catch (const NoWedgeError&) {
              // Both methods must agree that there is no wedge.
              EXPECT_THROW(wedge.solve_numerically(state), NoWedgeError);
              ++without_wedge;
            }
          }
  // 5·6·5·5·2 = 1500 cases; wedges fail to exist only where β ≤ φ_w (active).
  EXPECT_EQ(compared + without_wedge, 1500);
  EXPECT_GT(compared, 1300);
}

TEST(KrauseHettlerWedge, RejectsGeometryWithoutWedge)
{
  const auto make = [](double beta, double phi_i, double phi_w, double lambda, double half) {
    return KrauseHettlerWedge(wing(beta * deg, 0.13, half, lambda * deg),
                              {phi_i * deg, phi_w * deg, 1600});
  };
  // Free surface steeper than the internal friction angle.
  EXPECT_THROW(make(35, 20, 15, 25, 0.3).solve_closed_form(EarthPressureState::active),
               NoWedgeError);
  // Wing flatter than the wall friction angle: no active slip.
  EXPECT_THROW(make(25, 45, 30, 15, 0.3).solve_numerically(EarthPressureState::active),
               NoWedgeError);
  // β + φ_i + φ_w + λ ≥ 180°: the passive force polygon cannot close.
  EXPECT_THROW(make(60, 60, 40, 30, 0.3).solve_closed_form(EarthPressureState::passive),
               NoWedgeError);
  // Magnetite's passive slip plane reaches 0.286 m: beyond a 0.2 m half width.
  const auto& mag = paper[2];
  EXPECT_THROW(make(35, mag.phi_i, mag.phi_w, mag.lambda, 0.2)
                   .solve_closed_form(EarthPressureState::passive),
               NoWedgeError);
  EXPECT_NO_THROW(make(35, mag.phi_i, mag.phi_w, mag.lambda, 0.3)
                      .solve_closed_form(EarthPressureState::passive));
  EXPECT_THROW(make(35, 46, 26, 15, -1.0), std::invalid_argument);
}

TEST(WedgePadPressures, ReproducesTable3PressuresAsTheRigComparesThem)
{
  for (const auto& m : paper) {
    SCOPED_TRACE(m.name);
    beltsim::trough::TroughSection rig; // as rig_wedge()
    rig.surcharge_angle = m.lambda * deg;
    const WedgePadPressures p =
        wedge_pad_pressures(rig, {m.phi_i * deg, m.phi_w * deg, m.bulk_density}, 0.055);
    expect_matches_table(p.active / 1e3, m.active_pressure_kPa, 0.1, "active pressure [kPa]");
    expect_matches_table(p.passive / 1e3, m.passive_pressure_kPa, 0.1, "passive pressure [kPa]");
    // The same numbers as the wedge and pad load computed step by step, to the bit.
    const auto wedge = rig_wedge(m);
    EXPECT_EQ(p.active, pad_normal_load(wedge.solve_closed_form(EarthPressureState::active).thrust,
                                        m.phi_w * deg, 0.055, 0.13)
                            .normal_pressure);
    EXPECT_EQ(p.passive,
              pad_normal_load(wedge.solve_closed_form(EarthPressureState::passive).thrust,
                              m.phi_w * deg, 0.055, 0.13)
                  .normal_pressure);
  }
}
