#include "calibration/periodic_shear_test.h"

#include "dem/particles/lattice_insertion.h"
#include "dem/system/dem_system.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace beltsim::calibration {
namespace {

using dem::Vec3;

// A plate spanning x0..x1 and the cell's width (with a margin), at height z, with triangular
// ridges across the shear direction: `pitch` apart, `ridge` high, pointing up (+1) or down (-1).
// Flat plates would let the layer slide along them at the wall friction instead of shearing it.
dem::TriangleMesh make_ridged_plate(double x0, double x1, double width, double z, double pitch,
                                    double ridge, int direction, int material)
{
  const int segments = 2 * static_cast<int>(std::ceil((x1 - x0) / pitch));
  const double margin = 0.1 * width;
  std::vector<Vec3> vertices;
  for (int k = 0; k <= segments; ++k) {
    const double x = x0 + 0.5 * pitch * k, zk = z + direction * (k % 2 == 1 ? ridge : 0.0);
    vertices.emplace_back(x, -margin, zk);
    vertices.emplace_back(x, width + margin, zk);
  }
  std::vector<std::array<int, 3>> triangles;
  for (int k = 0; k < segments; ++k) {
    const int a = 2 * k, b = 2 * k + 2, c = 2 * k + 3, d = 2 * k + 1;
    triangles.push_back({a, b, c});
    triangles.push_back({a, c, d});
  }
  return dem::TriangleMesh(std::move(vertices), std::move(triangles), material);
}

// Force of the particles on the top plate [N] in this step.
Vec3 plate_force(const dem::DemSystem& dem, int plate)
{
  Vec3 f = Vec3::Zero();
  dem.wall_contacts().for_each([&](const dem::WallContactRecord& r) {
    if (r.wall == plate)
      f -= r.force;
  });
  return f;
}

} // namespace

dem::MaterialTable periodic_shear_materials(const dem::Material& solid,
                                            const dem::PairProperties& pair)
{
  dem::PairProperties smooth = pair;
  smooth.friction = 0.0;
  smooth.rolling_friction = 0.0;
  smooth.cohesion_energy_density = 0.0;
  dem::MaterialTable materials;
  const PeriodicShearMaterials ids;
  materials.add(solid, pair);
  materials.add({"plate", solid.youngs_modulus, solid.poisson_ratio, solid.density}, pair);
  materials.add({"side wall", solid.youngs_modulus, solid.poisson_ratio, solid.density}, pair);
  for (int m : {ids.particle, ids.plate, ids.side_wall})
    materials.set_pair(ids.side_wall, m, smooth);
  return materials;
}

PeriodicShearResult
run_periodic_shear(const PeriodicShearSettings& test, const dem::DemSettings& settings,
                   const dem::MaterialTable& materials, const PeriodicShearMaterials& ids,
                   const dem::SizeDistributionSettings& sizes, std::ostream* progress)
{
  const auto start = std::chrono::steady_clock::now();
  const auto distribution = dem::make_size_distribution(sizes);
  const double d_max = distribution->max_diameter();
  if (std::min({test.length, test.width, test.height}) < 5 * d_max)
    throw std::invalid_argument("periodic shear: the cell must be at least 5 particle diameters "
                                "long, wide and high");
  const double ridge = 0.5 * d_max, pitch = d_max;

  dem::DemSettings s = settings;
  s.gravity = Vec3::Zero(); // an element test: no stress gradient across the layer
  s.periodic_x = true;
  s.domain_lower = Vec3(0, -0.5 * test.width, -test.height);
  s.domain_upper = Vec3(test.length, 1.5 * test.width, 3 * test.height);
  dem::DemSystem dem(s, materials);
  dem.walls().add_plane({Vec3::Zero(), Vec3::UnitY(), ids.side_wall, Vec3::Zero()});
  dem.walls().add_plane({Vec3(0, test.width, 0), -Vec3::UnitY(), ids.side_wall, Vec3::Zero()});
  // The plates reach 2 pitches past the periodic cell; the top one also covers its travel.
  const double over = 2 * pitch;
  dem.walls().add_mesh(
      make_ridged_plate(-over, test.length + over, test.width, 0.0, pitch, ridge, +1, ids.plate));
  const double top_start = 2 * ridge + test.height + 0.1 * d_max;
  const int top =
      dem.walls().add_mesh(make_ridged_plate(-over - test.shear_distance, test.length + over,
                                             test.width, top_start, pitch, ridge, -1, ids.plate));

  std::mt19937_64 rng(test.seed);
  double diameter_sum = 0.0;
  for (const auto& p :
       dem::lattice_insertion(Vec3(0, 0, ridge), Vec3(test.length, test.width, ridge + test.height),
                              *distribution, 10000000, rng)) {
    dem.add_particle(p.x, p.radius, ids.particle);
    diameter_sum += 2 * p.radius;
  }
  const std::size_t n = dem.particles().n_owned();
  if (n == 0)
    throw std::invalid_argument("periodic shear: no particle fits the cell");
  const double d_mean = diameter_sum / n;
  const double density = materials.material(ids.particle).density;

  dem::TriangleMesh& plate = dem.walls().mesh(top);
  std::vector<Vec3> reference(plate.n_vertices()), moved(reference.size()),
      velocity(reference.size());
  for (std::size_t v = 0; v < reference.size(); ++v)
    reference[v] = plate.reference_vertex(v);
  const double area = test.length * test.width, target = test.normal_stress * area;
  const double dt = s.time_step;
  const long consolidation_steps = static_cast<long>(std::ceil(test.consolidation_time / dt));
  const long shear_steps =
      static_cast<long>(std::ceil(test.shear_distance / test.shear_speed / dt));
  // The servo moves the plate in proportion to the stress error: fast while the loose lattice
  // (about half the final solid fraction, and without gravity) consolidates; during the shear at
  // the shear speed per unit error, plus an integral part (time constant 0.05 s) that supplies
  // the steady speed of dilation or contraction, which a proportional servo alone would follow
  // only with a lasting stress error.
  const double fill_servo_speed = test.height / test.consolidation_time;
  constexpr double integral_time = 0.05; // [s]
  double z = top_start, x = 0.0, integral_speed = 0.0;
  Vec3 force = Vec3::Zero();
  PeriodicShearResult result{};
  result.particles = n;
  const long sample_every = std::max<long>(1, shear_steps / 400);
  Vec3 sample_force = Vec3::Zero();
  for (long k = 0; k < consolidation_steps + shear_steps; ++k) {
    const bool shearing = k >= consolidation_steps;
    const double error = std::clamp((target - force.z()) / target, -1.0, 1.0);
    double vz = -fill_servo_speed * error;
    if (shearing) {
      integral_speed -= test.shear_speed * error * dt / integral_time;
      vz = -test.shear_speed * error + integral_speed;
    }
    const Vec3 v(shearing ? test.shear_speed : 0.0, 0.0, vz);
    x += v.x() * dt;
    z += v.z() * dt;
    for (std::size_t i = 0; i < reference.size(); ++i) {
      moved[i] = reference[i] + Vec3(x, 0.0, z - top_start);
      velocity[i] = v;
    }
    plate.set_vertex_state(moved, velocity);
    dem.step();
    force = plate_force(dem, top);
    if (!shearing)
      continue;
    sample_force += force;
    if ((k - consolidation_steps + 1) % sample_every == 0) {
      sample_force /= static_cast<double>(sample_every);
      // The layer holds the plate back: its force on the plate points against the motion.
      result.trace.push_back({x, -sample_force.x() / area, sample_force.z() / area, z - 2 * ridge});
      sample_force.setZero();
    }
    if (progress && (k - consolidation_steps) % (shear_steps / 10 + 1) == 0)
      *progress << "shear: " << test.normal_stress << " Pa, displacement " << x << " m, tan phi "
                << -force.x() / std::max(force.z(), 1e-300) << std::endl;
  }

  double tau = 0.0, sigma = 0.0, ratio2 = 0.0;
  std::size_t m = 0;
  for (const auto& p : result.trace)
    if (p.displacement >= 0.5 * test.shear_distance) {
      tau += p.shear_stress;
      sigma += p.normal_stress;
      ++m;
    }
  if (m == 0 || !(sigma > 0.0))
    throw std::runtime_error("periodic shear: the plate lost contact with the layer");
  result.friction_coefficient = tau / sigma;
  for (const auto& p : result.trace)
    if (p.displacement >= 0.5 * test.shear_distance) {
      const double dr = p.shear_stress / p.normal_stress - result.friction_coefficient;
      ratio2 += dr * dr;
    }
  result.friction_spread = std::sqrt(ratio2 / m);
  result.normal_stress = sigma / m;
  const double height = result.trace.back().sample_height;
  result.inertial_number =
      test.shear_speed / height * d_mean * std::sqrt(density / result.normal_stress);
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

} // namespace beltsim::calibration
