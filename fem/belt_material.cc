#include "fem/belt_material.h"

#include <stdexcept>

namespace beltsim::fem {

VoigtMatrix orthotropic_stiffness(const BeltMaterial& m)
{
  const double e1 = m.longitudinal_modulus, e2 = m.transverse_modulus, e3 = m.transverse_modulus;
  const double nu = m.poisson_ratio;
  if (e1 <= 0 || e2 <= 0 || m.shear_modulus <= 0)
    throw std::invalid_argument("BeltMaterial: moduli must be positive");

  // Compliance of the normal block, S_ij = -nu_ij / E_i (Jones, Mechanics of
  // Composite Materials, ch. 2), symmetric because nu_ij / E_i = nu_ji / E_j.
  const double s[3][3] = {
      {1 / e1, -nu / e1, -nu / e1}, {-nu / e1, 1 / e2, -nu / e2}, {-nu / e1, -nu / e2, 1 / e3}};
  // Invert the 3x3 block by cofactors.
  const double det = s[0][0] * (s[1][1] * s[2][2] - s[1][2] * s[2][1]) -
                     s[0][1] * (s[1][0] * s[2][2] - s[1][2] * s[2][0]) +
                     s[0][2] * (s[1][0] * s[2][1] - s[1][1] * s[2][0]);
  if (det <= 0)
    throw std::invalid_argument("BeltMaterial: Poisson ratio makes the stiffness indefinite");

  VoigtMatrix c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      // Inverse = transposed cofactor matrix / det.
      c[i][j] = (s[j1][i1] * s[j2][i2] - s[j1][i2] * s[j2][i1]) / det;
    }
  for (int k = 3; k < 6; ++k)
    c[k][k] = m.shear_modulus;
  return c;
}

StiffnessTensor stiffness_in_panel(const BeltMaterial& material, double tangent_y, double tangent_z)
{
  const VoigtMatrix c = orthotropic_stiffness(material);
  // Voigt index of the symmetric index pair (a, b).
  const int voigt[3][3] = {{0, 5, 4}, {5, 1, 3}, {4, 3, 2}};
  // q[i][a] = e_i . m_a, with material axes m_1 = x, m_2 = tangent, m_3 = normal.
  const double q[3][3] = {{1, 0, 0}, {0, tangent_y, -tangent_z}, {0, tangent_z, tangent_y}};

  StiffnessTensor local{};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int p = 0; p < 3; ++p)
        for (int r = 0; r < 3; ++r)
          local[((a * 3 + b) * 3 + p) * 3 + r] = c[voigt[a][b]][voigt[p][r]];

  // C_ijkl = Q_ia Q_jb Q_kc Q_ld C'_abcd, done one index at a time.
  StiffnessTensor out = local;
  for (int slot = 0; slot < 4; ++slot) {
    StiffnessTensor next{};
    const int stride = slot == 0 ? 27 : slot == 1 ? 9 : slot == 2 ? 3 : 1;
    for (int idx = 0; idx < 81; ++idx) {
      const int digit = (idx / stride) % 3;
      const int base = idx - digit * stride;
      double sum = 0;
      for (int a = 0; a < 3; ++a)
        sum += q[digit][a] * out[base + a * stride];
      next[idx] = sum;
    }
    out = next;
  }
  return out;
}

} // namespace beltsim::fem
