#include "dem/contact/restitution.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace beltsim::dem {

namespace {

// Restitution of the Hertz contact with Tsuji-type damping, independent of the DEM code:
// m d'' = -4/3 E* sqrt(R*) d^(3/2) - 2 sqrt(5/6) beta sqrt(2 E* sqrt(R* d) m) d'
// in units where the impact speed is 1 and the stiffness term is s^(3/2) reads
// s'' = -s^(3/2) + sqrt(5) beta s^(1/4) s'.  Classical RK4 until s returns to 0.
double hertz_restitution(double beta)
{
  const double c = -std::sqrt(5.0) * beta;
  auto accel = [c](double s, double u) {
    const double sp = std::max(s, 0.0);
    return -sp * std::sqrt(sp) - c * std::sqrt(std::sqrt(sp)) * u;
  };
  const double h = 2e-4;
  double s = 0.0, u = 1.0;
  for (int step = 0; step < 1000000; ++step) {
    const double k1s = u, k1u = accel(s, u);
    const double k2s = u + 0.5 * h * k1u, k2u = accel(s + 0.5 * h * k1s, k2s);
    const double k3s = u + 0.5 * h * k2u, k3u = accel(s + 0.5 * h * k2s, k3s);
    const double k4s = u + h * k3u, k4u = accel(s + h * k3s, k4s);
    const double s_next = s + h / 6.0 * (k1s + 2 * k2s + 2 * k3s + k4s);
    const double u_next = u + h / 6.0 * (k1u + 2 * k2u + 2 * k3u + k4u);
    if (s_next <= 0.0 && u_next < 0.0)
      return -(u + s / (s - s_next) * (u_next - u));
    s = s_next;
    u = u_next;
  }
  return 0.0;
}

} // namespace

TEST(Restitution, LinearDampingRatioFormula)
{
  // beta = ln e / sqrt(ln^2 e + pi^2): e = 1 gives 0, and e = exp(-pi) gives -1/sqrt(2).
  EXPECT_DOUBLE_EQ(damping_ratio_from_restitution(1.0), 0.0);
  EXPECT_NEAR(damping_ratio_from_restitution(std::exp(-M_PI)), -1.0 / std::sqrt(2.0), 1e-14);
  EXPECT_THROW(damping_ratio_from_restitution(0.0), std::invalid_argument);
  EXPECT_THROW(damping_ratio_from_restitution(1.1), std::invalid_argument);
}

TEST(Restitution, TsujiDampedHertzRestitutesE)
{
  for (double e : {0.05, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99})
    EXPECT_NEAR(hertz_restitution(damping_ratio_from_restitution(e)), e, 1e-5) << e;
}

} // namespace beltsim::dem
