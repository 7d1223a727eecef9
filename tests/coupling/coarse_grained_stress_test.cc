// The coarse-grained contact stress of a regular packing against the lattice's exact stress.
#include "compressed_lattice.h"
#include "coupling/coarse_grained_stress.h"

#include <gtest/gtest.h>

namespace beltsim::coupling {

// A simple cubic lattice of spheres, overlapping by different amounts along y and z, in a box
// periodic along x: each contact force f_y (f_z) acts over a lattice cell's face, so
// sigma_yy = f_y / (d_x d_z) and sigma_zz = f_z / (d_x d_y) exactly, away from the lattice's
// edges.  The kernel then has to integrate to one over the cross-section and the bin.
TEST(CoarseGrainedStress, EqualsTheStressOfAUniformlyCompressedLattice)
{
  using Lattice = test::CompressedLattice;
  constexpr double dx = Lattice::dx, dy = Lattice::dy, dz = Lattice::dz;
  constexpr int ny = Lattice::ny;
  dem::DemSystem dem(Lattice::settings(), Lattice::materials());
  Lattice::fill(dem);
  dem.keep_pair_forces(true);
  dem.step();
  // The DEM's own pair forces along y and z, on a particle in the middle.
  double fy = 0.0, fz = 0.0;
  const dem::VerletList& list = dem.neighbours();
  for (std::size_t i = 0; i < list.n_rows(); ++i)
    for (std::size_t k = list.row_begin(i); k < list.row_end(i); ++k) {
      fy = std::max(fy, std::abs(dem.pair_forces()[k].y()));
      fz = std::max(fz, std::abs(dem.pair_forces()[k].z()));
    }
  ASSERT_GT(fz, fy);

  // A kernel narrower than the lattice spacing d would alias the lattice: its k = 2 pi / d
  // harmonic survives by exp(-2 pi^2 w^2 / d^2), 0.1 % at w = 0.6 d.  The box holds one span, or
  // two spans of half its length: each span, and their mean, must give the lattice's stress.
  const double width = 0.006;
  for (int spans : {1, 2}) {
    const double span = Lattice::box / spans;
    const BeltWall wall = Lattice::belt_wall(spans);
    const BeltWaveMotion motion(wall, Frame::lab, PeriodicBeltField(5, 2, span));
    CoarseGrainedStress stress({{0.0, 0.0}, {0.3 * ny * dy, 0.0}}, 4, span, spans, width);
    stress.sample(dem, motion);
    // Only a lattice of equal spheres at rest: the contact part is the whole stress.
    const double syy = fy / (dx * dz), szz = fz / (dx * dy);
    for (std::size_t b = 0; b < 4; ++b)
      for (int k = -1; k < spans; ++k) {
        const dem::Mat3 sigma = k < 0 ? stress.mean(0, b) : stress.mean(0, b, k);
        EXPECT_NEAR(sigma(1, 1), syy, 0.01 * syy) << spans << " spans, bin " << b << ", span " << k;
        EXPECT_NEAR(sigma(2, 2), szz, 0.01 * szz) << spans << " spans, bin " << b << ", span " << k;
        EXPECT_NEAR(sigma(1, 2), 0.0, 1e-6 * szz);
        const double ratio = k < 0 ? stress.lateral_ratio(0, b) : stress.lateral_ratio(0, b, k);
        EXPECT_NEAR(ratio, (fy * dy) / (fz * dz), 0.02 * fy / fz);
      }
  }
}

} // namespace beltsim::coupling
