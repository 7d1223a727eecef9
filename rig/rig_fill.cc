#include "rig/rig_fill.h"

#include "dem/particles/lattice_insertion.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <unordered_map>

namespace beltsim::rig {
namespace {

// Random sequential insertion of non-overlapping spheres in the box [lower, upper] where
// `inside` holds, as LIGGGHTS's insert/pack: the count that would fill `fraction` of the
// accepted volume (estimated by sampling), each particle tried at up to 50 random positions.
// Random insertion jams near a solid fraction of 0.38, so the count reached may be lower.
std::vector<dem::InsertedParticle>
random_insertion(const dem::Vec3& lower, const dem::Vec3& upper, const dem::SizeDistribution& sizes,
                 double fraction, std::mt19937_64& rng,
                 const std::function<bool(const dem::Vec3&, double)>& inside)
{
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const dem::Vec3 span = upper - lower;
  const auto draw = [&] {
    return dem::Vec3(lower.x() + span.x() * u01(rng), lower.y() + span.y() * u01(rng),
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
  const auto target = static_cast<std::size_t>(fraction * volume / v_mean);

  // Hash grid of cell size d_max: a new sphere can only overlap spheres in the 27 cells around.
  const auto cell = [&](const dem::Vec3& x) {
    return std::array<long, 3>{std::lround(std::floor((x.x() - lower.x()) / d_max)),
                               std::lround(std::floor((x.y() - lower.y()) / d_max)),
                               std::lround(std::floor((x.z() - lower.z()) / d_max))};
  };
  const auto hash = [](long i, long j, long k) {
    return (i * 73856093) ^ (j * 19349663) ^ (k * 83492791);
  };
  std::unordered_multimap<long, std::size_t> grid;
  std::vector<dem::InsertedParticle> out;
  for (std::size_t n = 0; n < target; ++n) {
    const double r = 0.5 * sizes.sample(rng);
    for (int attempt = 0; attempt < 50; ++attempt) {
      const dem::Vec3 x = draw();
      if (!inside(x, r))
        continue;
      const auto c = cell(x);
      bool free = true;
      for (long i = c[0] - 1; i <= c[0] + 1 && free; ++i)
        for (long j = c[1] - 1; j <= c[1] + 1 && free; ++j)
          for (long k = c[2] - 1; k <= c[2] + 1 && free; ++k) {
            const auto range = grid.equal_range(hash(i, j, k));
            for (auto it = range.first; it != range.second && free; ++it) {
              const dem::InsertedParticle& q = out[it->second];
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

} // namespace

FillReport fill_rig(dem::DemSystem& dem, const RigGeometry& g, const dem::SizeDistribution& sizes,
                    int material, const FillSettings& s, const Stepper& advance)
{
  if (!(s.overfill >= 1.0) || !(s.settle_time >= 0.0) || !(s.resettle_time >= 0.0))
    throw std::invalid_argument("fill: overfill must be >= 1 and settling times >= 0");
  FillReport report;
  const double dt = dem.settings().time_step;
  auto& p = dem.particles();
  const std::size_t removed_before = dem.removed_particles();
  // What the rig holds now; an interrupted fill reports it too.
  const auto finish = [&] {
    report.lost = dem.removed_particles() - removed_before - report.removed_by_shaping;
    report.particles = p.n_owned();
    for (std::size_t i = 0; i < p.n_owned(); ++i)
      report.mass += p.mass[i];
    report.bulk_density = report.mass / (g.trough.fill_area() * g.trough.length);
    report.kinetic_energy = dem.kinetic_energy();
    return report;
  };

  // 1. Generate particles in the cross-section.
  std::mt19937_64 rng(s.seed);
  const double y_top = g.trough.top_half_width();
  std::vector<dem::InsertedParticle> generated;
  if (s.method == FillMethod::lattice) {
    const double z_top = s.overfill * g.trough.fill_surface_height(0.0) + sizes.max_diameter();
    const auto inside = [&](const dem::Vec3& x, double r) {
      return g.trough.inside(x.y(), x.z(), r) &&
             x.z() <= s.overfill * g.trough.fill_surface_height(x.y()) + r;
    };
    generated = dem::lattice_insertion({0.0, -y_top, 0.0}, {g.trough.length, y_top, z_top}, sizes,
                                       std::numeric_limits<std::size_t>::max(), rng, inside);
  } else {
    // Clear of the end walls; above the sides' tops the column keeps the trough's width.
    const auto inside = [&](const dem::Vec3& x, double r) {
      return x.x() >= r && x.x() <= g.trough.length - r && x.z() <= s.pour_height - r &&
             g.trough.inside(x.y(), x.z(), r);
    };
    generated = random_insertion({0.0, -y_top, 0.0}, {g.trough.length, y_top, s.pour_height}, sizes,
                                 s.pour_fraction, rng, inside);
  }
  for (const auto& q : generated)
    dem.add_particle(q.x, q.radius, material);
  report.generated = p.n_owned();

  // 2. Settle at β₀.
  if (!advance(std::lround(s.settle_time / dt)))
    return finish();

  // 3. Remove the particles whose centre lies above the target surface: they are moved far
  //    below the domain, so the DEM's own removal drops them with their contact history.
  for (std::size_t i = 0; i < p.n_owned(); ++i)
    if (p.x[i].z() > g.trough.fill_surface_height(p.x[i].y())) {
      p.x[i].z() = dem.settings().domain_lower.z() - 1.0;
      ++report.removed_by_shaping;
    }
  dem.request_rebuild();

  // 4. Settle again.
  advance(std::lround(s.resettle_time / dt));
  return finish();
}

} // namespace beltsim::rig
