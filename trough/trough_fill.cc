#include "trough/trough_fill.h"

#include "dem/particles/lattice_insertion.h"
#include "dem/particles/random_insertion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace beltsim::trough {

FillReport fill_trough(dem::DemSystem& dem, const TroughSection& t,
                       const dem::SizeDistribution& sizes, int material, const FillSettings& s,
                       const Stepper& advance)
{
  if (!(s.overfill >= 1.0) || !(s.settle_time >= 0.0) || !(s.resettle_time >= 0.0))
    throw std::invalid_argument("fill: overfill must be >= 1 and settling times >= 0");
  FillReport report;
  const double dt = dem.settings().time_step;
  auto& p = dem.particles();
  // Counts and mass over all ranks when the DEM is distributed (every call is collective).
  const auto count = [&](std::size_t local) {
    return static_cast<std::size_t>(dem.sum_over_ranks(static_cast<double>(local)));
  };
  const std::size_t removed_before = dem.totals_over_ranks().removed;
  // What the trough holds now; an interrupted fill reports it too.
  const auto finish = [&] {
    const dem::DemSystem::Totals totals = dem.totals_over_ranks();
    report.lost = totals.removed - removed_before - report.removed_by_shaping;
    report.particles = totals.particles;
    for (std::size_t i = 0; i < p.n_owned(); ++i)
      report.mass += p.mass[i];
    report.mass = dem.sum_over_ranks(report.mass);
    report.bulk_density = report.mass / (t.fill_area() * t.length);
    report.kinetic_energy = dem.kinetic_energy();
    return report;
  };

  // 1. Generate particles in the cross-section.
  std::mt19937_64 rng(s.seed);
  const double y_top = t.top_half_width();
  std::vector<dem::InsertedParticle> generated;
  if (s.method == FillMethod::lattice) {
    const double z_top = s.overfill * t.fill_surface_height(0.0) + sizes.max_diameter();
    const auto inside = [&](const dem::Vec3& x, double r) {
      return t.inside(x.y(), x.z(), r) && x.z() <= s.overfill * t.fill_surface_height(x.y()) + r;
    };
    generated = dem::lattice_insertion({0.0, -y_top, 0.0}, {t.length, y_top, z_top}, sizes,
                                       std::numeric_limits<std::size_t>::max(), rng, inside);
  } else if (s.method == FillMethod::given) {
    for (const auto& q : s.given)
      generated.push_back({q.x, q.radius});
  } else {
    // Clear of the end walls; above the sides' tops the column keeps the trough's width.
    const auto inside = [&](const dem::Vec3& x, double r) {
      return x.x() >= r && x.x() <= t.length - r && x.z() <= s.pour_height - r &&
             t.inside(x.y(), x.z(), r);
    };
    generated = dem::random_insertion({0.0, -y_top, 0.0}, {t.length, y_top, s.pour_height}, sizes,
                                      s.pour_fraction, rng, inside);
  }
  for (std::size_t k = 0; k < generated.size(); ++k) {
    const std::size_t before = p.n_owned();
    dem.add_particle(generated[k].x, generated[k].radius, material);
    // Under a domain decomposition only the owning rank adds it.
    if (s.method == FillMethod::given && p.n_owned() > before)
      p.v[before] = s.given[k].v;
  }
  report.generated = count(p.n_owned());

  // 2. Settle (the rig: with its sides at β₀).
  if (!advance(std::lround(s.settle_time / dt)))
    return finish();

  // 3. Remove the particles whose centre lies above the target surface: they are moved far
  //    below the domain, so the DEM's own removal drops them with their contact history.
  std::size_t shaped = 0;
  for (std::size_t i = 0; i < p.n_owned(); ++i)
    if (p.x[i].z() > t.fill_surface_height(p.x[i].y())) {
      p.x[i].z() = dem.settings().domain_lower.z() - 1.0;
      ++shaped;
    }
  report.removed_by_shaping = count(shaped);
  dem.request_rebuild();

  // 4. Settle again: at least one step, which drops the particles shaped off (a given packing
  //    started as it is has no settling).
  advance(std::max(1L, std::lround(s.resettle_time / dt)));
  return finish();
}

void write_fill_report(dem::OutputArchive& out, const FillReport& report)
{
  for (std::size_t n : {report.generated, report.removed_by_shaping, report.lost, report.particles})
    out.put<std::uint64_t>(n);
  for (double v : {report.mass, report.bulk_density, report.kinetic_energy})
    out.put(v);
}

FillReport read_fill_report(dem::InputArchive& in)
{
  FillReport report;
  for (std::size_t* n :
       {&report.generated, &report.removed_by_shaping, &report.lost, &report.particles})
    *n = in.get<std::uint64_t>();
  for (double* v : {&report.mass, &report.bulk_density, &report.kinetic_energy})
    *v = in.get<double>();
  return report;
}

} // namespace beltsim::trough
