// The slope fit on synthetic cones of known angle.
#include "calibration/heap_slope.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using beltsim::calibration::fit_heap_slope;
using beltsim::dem::Vec3;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

// Spheres of diameter d on a cubic lattice filling the cone z + r ≤ h − ρ tan α,
// flattened at the top to a plateau of radius `plateau`.
void fill_cone(double alpha, double h, double d, std::vector<Vec3>& x, std::vector<double>& r,
               double plateau = 0.0)
{
  const double extent = plateau + h / std::tan(alpha);
  for (double px = -extent; px <= extent; px += d)
    for (double py = -extent; py <= extent; py += d)
      for (double pz = 0.5 * d;
           pz + 0.5 * d <= h - std::max(0.0, std::hypot(px, py) - plateau) * std::tan(alpha);
           pz += d) {
        x.emplace_back(px, py, pz);
        r.push_back(0.5 * d);
      }
}

} // namespace

TEST(HeapSlope, RecoversTheAngleOfLatticeCones)
{
  for (const double alpha : {25.0, 32.0, 38.0}) {
    std::vector<Vec3> x;
    std::vector<double> r;
    fill_cone(alpha * deg, 0.1, 0.005, x, r);
    const auto slope = fit_heap_slope(x, r, Vec3::Zero(), 0.0, 0.005);
    // A lattice surface is a staircase one diameter deep: 0.5° covers it.
    EXPECT_NEAR(slope.angle / deg, alpha, 0.5) << alpha;
    EXPECT_NEAR(slope.height, 0.1, 0.005);
    EXPECT_GT(slope.surface_points, 8);
  }
}

TEST(HeapSlope, IgnoresThePlateauOfATruncatedHeap)
{
  // A short column slumps into a truncated cone; its flat top must not
  // flatten the fitted flank.
  std::vector<Vec3> x;
  std::vector<double> r;
  fill_cone(30 * deg, 0.06, 0.005, x, r, 0.04);
  EXPECT_NEAR(fit_heap_slope(x, r, Vec3::Zero(), 0.0, 0.005).angle / deg, 30.0, 1.0);
}

TEST(HeapSlope, IgnoresTheAxisPositionOnlyIfTold)
{
  std::vector<Vec3> x;
  std::vector<double> r;
  fill_cone(30 * deg, 0.1, 0.005, x, r);
  for (auto& p : x)
    p += Vec3(0.3, -0.2, 0.01);
  const auto slope = fit_heap_slope(x, r, Vec3(0.3, -0.2, 0.0), 0.01, 0.005);
  EXPECT_NEAR(slope.angle / deg, 30.0, 0.5);
  EXPECT_THROW(fit_heap_slope({Vec3::Zero()}, {0.005}, Vec3::Zero(), 0.0, 0.005),
               std::runtime_error);
}
