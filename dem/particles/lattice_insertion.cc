#include "dem/particles/lattice_insertion.h"

#include <cmath>

namespace beltsim::dem {

std::vector<InsertedParticle>
lattice_insertion(const Vec3& lower, const Vec3& upper, const SizeDistribution& sizes,
                  std::size_t max_count, std::mt19937_64& rng,
                  const std::function<bool(const Vec3&, double)>& accept)
{
  const double a = 1.05 * sizes.max_diameter();
  int n[3];
  for (int d = 0; d < 3; ++d)
    n[d] = static_cast<int>(std::floor((upper[d] - lower[d]) / a));
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<InsertedParticle> out;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        if (out.size() >= max_count)
          return out;
        const double r = 0.5 * sizes.sample(rng);
        // The sphere stays inside its own cell, so no two overlap.
        const double play = 0.5 * a - r;
        const Vec3 x = lower + a * Vec3(i + 0.5, j + 0.5, k + 0.5) +
                       play * Vec3(unit(rng), unit(rng), unit(rng));
        if (!accept || accept(x, r))
          out.push_back({x, r});
      }
  return out;
}

} // namespace beltsim::dem
