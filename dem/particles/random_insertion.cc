#include "dem/particles/random_insertion.h"

#include <array>
#include <cmath>
#include <numbers>
#include <unordered_map>

namespace beltsim::dem {

std::vector<InsertedParticle>
random_insertion(const Vec3& lower, const Vec3& upper, const SizeDistribution& sizes,
                 double solid_fraction, std::mt19937_64& rng,
                 const std::function<bool(const Vec3&, double)>& accept)
{
  const auto inside = [&](const Vec3& x, double r) { return !accept || accept(x, r); };
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const Vec3 span = upper - lower;
  const auto draw = [&] {
    return Vec3(lower.x() + span.x() * u01(rng), lower.y() + span.y() * u01(rng),
                lower.z() + span.z() * u01(rng));
  };
  const double d_max = sizes.max_diameter();
  int hits = 0;
  const int samples = 100000;
  for (int k = 0; k < samples; ++k)
    hits += inside(draw(), 0.5 * d_max) ? 1 : 0;
  const double volume = span.x() * span.y() * span.z() * hits / samples;
  // Mean particle volume of the distribution, by sampling.
  double v_mean = 0.0;
  for (int k = 0; k < 1000; ++k)
    v_mean += std::numbers::pi / 6.0 * std::pow(sizes.sample(rng), 3) / 1000.0;
  const auto target = static_cast<std::size_t>(solid_fraction * volume / v_mean);

  // Hash grid of cell size d_max: a new sphere can only overlap spheres in the 27 cells around.
  const auto cell = [&](const Vec3& x) {
    return std::array<long, 3>{std::lround(std::floor((x.x() - lower.x()) / d_max)),
                               std::lround(std::floor((x.y() - lower.y()) / d_max)),
                               std::lround(std::floor((x.z() - lower.z()) / d_max))};
  };
  const auto hash = [](long i, long j, long k) {
    return (i * 73856093) ^ (j * 19349663) ^ (k * 83492791);
  };
  std::unordered_multimap<long, std::size_t> grid;
  std::vector<InsertedParticle> out;
  for (std::size_t n = 0; n < target; ++n) {
    const double r = 0.5 * sizes.sample(rng);
    for (int attempt = 0; attempt < 50; ++attempt) {
      const Vec3 x = draw();
      if (!inside(x, r))
        continue;
      const auto c = cell(x);
      bool free = true;
      for (long i = c[0] - 1; i <= c[0] + 1 && free; ++i)
        for (long j = c[1] - 1; j <= c[1] + 1 && free; ++j)
          for (long k = c[2] - 1; k <= c[2] + 1 && free; ++k) {
            const auto range = grid.equal_range(hash(i, j, k));
            for (auto it = range.first; it != range.second && free; ++it) {
              const InsertedParticle& q = out[it->second];
              const double reach = r + q.radius;
              free = (q.x - x).squaredNorm() >= reach * reach;
            }
          }
      if (!free)
        continue;
      grid.emplace(hash(c[0], c[1], c[2]), out.size());
      out.push_back({x, r});
      break;
    }
  }
  return out;
}

} // namespace beltsim::dem
