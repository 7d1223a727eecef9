#include "fem/belt_material.h"

#include <Eigen/Dense>
#include <cmath>
#include <gtest/gtest.h>

namespace beltsim::fem {
namespace {

Eigen::Matrix<double, 6, 6> as_matrix(const VoigtMatrix& c)
{
  Eigen::Matrix<double, 6, 6> m;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      m(i, j) = c[i][j];
  return m;
}

TEST(BeltMaterial, DefaultsAreThoseOfAnEP400Belt)
{
  const BeltMaterial m;
  EXPECT_NEAR(m.mass_per_area(), 10.4, 0.01); // kg/m^2
  // Belt modulus 10 x rated strength = 4000 N/mm over 9 mm.
  EXPECT_NEAR(m.longitudinal_modulus, 4000e3 / 9e-3, 0.02 * m.longitudinal_modulus);
  EXPECT_NEAR(m.shear_modulus, m.transverse_modulus / (2 * (1 + m.poisson_ratio)), 0.1e6);
}

TEST(BeltMaterial, UniaxialStressGivesEngineeringConstants)
{
  const BeltMaterial m;
  const Eigen::Matrix<double, 6, 6> c = as_matrix(orthotropic_stiffness(m));
  EXPECT_NEAR((c - c.transpose()).norm(), 0.0, 1e-9 * c.norm());
  using Eigensolver = Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>>;
  EXPECT_GT(Eigensolver(c).eigenvalues().minCoeff(), 0);

  Eigen::Matrix<double, 6, 1> sigma = Eigen::Matrix<double, 6, 1>::Zero();
  sigma[0] = 1.0e6; // longitudinal
  Eigen::Matrix<double, 6, 1> eps = c.fullPivLu().solve(sigma);
  EXPECT_NEAR(eps[0], 1.0e6 / m.longitudinal_modulus, 1e-12);
  EXPECT_NEAR(eps[1], -m.poisson_ratio * 1.0e6 / m.longitudinal_modulus, 1e-12);

  sigma.setZero();
  sigma[1] = 1.0e6; // transverse
  eps = c.fullPivLu().solve(sigma);
  EXPECT_NEAR(eps[1], 1.0e6 / m.transverse_modulus, 1e-12);
  // Reciprocity: nu_21 / E_2 = nu_12 / E_1.
  EXPECT_NEAR(eps[0], -m.poisson_ratio * 1.0e6 / m.longitudinal_modulus, 1e-12);

  sigma.setZero();
  sigma[5] = 1.0e6; // in-plane shear, engineering strain
  eps = c.fullPivLu().solve(sigma);
  EXPECT_NEAR(eps[5], 1.0e6 / m.shear_modulus, 1e-12);
}

TEST(BeltMaterial, PanelStiffnessIsTheMaterialStiffnessRotated)
{
  const BeltMaterial m;
  const VoigtMatrix local = orthotropic_stiffness(m);
  const double beta = 35 * M_PI / 180;
  const double t[3] = {0, std::cos(beta), std::sin(beta)};
  const double n[3] = {0, -std::sin(beta), std::cos(beta)};
  const StiffnessTensor c = stiffness_in_panel(m, t[1], t[2]);
  const auto at = [&](int i, int j, int k, int l) { return c[((i * 3 + j) * 3 + k) * 3 + l]; };

  // Energy of a unit strain along the panel tangent, normal and in shear.
  double tt = 0, nn = 0, xt = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) {
          tt += t[i] * t[j] * at(i, j, k, l) * t[k] * t[l];
          nn += n[i] * n[j] * at(i, j, k, l) * n[k] * n[l];
          const double e_ij = 0.5 * ((i == 0) * t[j] + (j == 0) * t[i]);
          const double e_kl = 0.5 * ((k == 0) * t[l] + (l == 0) * t[k]);
          xt += e_ij * at(i, j, k, l) * e_kl;
        }
  EXPECT_NEAR(tt, local[1][1], 1e-9 * local[1][1]);
  EXPECT_NEAR(nn, local[2][2], 1e-9 * local[2][2]);
  EXPECT_NEAR(xt, m.shear_modulus, 1e-9 * m.shear_modulus); // engineering shear strain 1
  EXPECT_NEAR(at(0, 0, 0, 0), local[0][0], 1e-9 * local[0][0]);
  // Major and minor symmetry survive the rotation.
  EXPECT_NEAR(at(0, 1, 2, 2), at(2, 2, 0, 1), 1e-6);
  EXPECT_NEAR(at(1, 2, 1, 1), at(2, 1, 1, 1), 1e-6);
}

TEST(BeltMaterial, RejectsIndefiniteMaterial)
{
  BeltMaterial m;
  m.poisson_ratio = 0.9; // det of the normal compliance block < 0 for E_1 / E_2 = 9
  EXPECT_THROW(orthotropic_stiffness(m), std::invalid_argument);
}

} // namespace
} // namespace beltsim::fem
