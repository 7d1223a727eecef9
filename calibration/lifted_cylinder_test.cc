#include "calibration/lifted_cylinder_test.h"

#include "dem/particles/lattice_insertion.h"
#include "dem/system/dem_system.h"
#include "dem/system/run_control.h"

#include <chrono>
#include <cmath>
#include <numbers>
#include <ostream>
#include <stdexcept>

namespace beltsim::calibration {
namespace {

using dem::Vec3;

// An open tube around the z axis from z = 0 to `height`, as a ring of quads.
dem::TriangleMesh make_tube(double radius, double height, int segments, int material)
{
  std::vector<Vec3> vertices;
  for (int level = 0; level < 2; ++level)
    for (int k = 0; k < segments; ++k) {
      const double phi = 2 * std::numbers::pi * k / segments;
      vertices.emplace_back(radius * std::cos(phi), radius * std::sin(phi), level * height);
    }
  std::vector<std::array<int, 3>> triangles;
  for (int k = 0; k < segments; ++k) {
    const int a = k, b = (k + 1) % segments, c = b + segments, d = a + segments;
    triangles.push_back({a, b, c});
    triangles.push_back({a, c, d});
  }
  return dem::TriangleMesh(std::move(vertices), std::move(triangles), material);
}

double rms_velocity(const dem::ParticleStore& p)
{
  double sum = 0.0;
  for (std::size_t i = 0; i < p.n_owned(); ++i)
    sum += p.v[i].squaredNorm();
  return std::sqrt(sum / std::max<std::size_t>(1, p.n_owned()));
}

} // namespace

LiftedCylinderResult
run_lifted_cylinder(const LiftedCylinderSettings& test, const dem::DemSettings& settings,
                    const dem::MaterialTable& materials, const LiftedCylinderMaterials& ids,
                    const dem::SizeDistributionSettings& sizes, std::ostream* progress)
{
  const auto start = std::chrono::steady_clock::now();
  const double R = 0.5 * test.cylinder_diameter;
  const auto distribution = dem::make_size_distribution(sizes);
  if (test.cylinder_diameter < 6 * distribution->max_diameter())
    throw std::invalid_argument("lifted cylinder: the tube must be at least 6 particle "
                                "diameters wide");

  dem::DemSettings s = settings;
  const double reach = R + 3 * test.fill_height; // the heap never spreads further than this
  s.domain_lower = Vec3(-reach, -reach, -0.05);
  s.domain_upper = Vec3(reach, reach, 4 * test.fill_height + test.settle_time * test.lift_speed);
  s.periodic_x = false;
  dem::DemSystem dem(s, materials);
  dem.walls().add_plane({Vec3::Zero(), Vec3::UnitZ(), ids.floor, Vec3::Zero()});
  const double tube_height = 1.2 * test.fill_height;
  const int tube = dem.walls().add_mesh(make_tube(R, tube_height, 48, ids.cylinder));

  std::mt19937_64 rng(test.seed);
  const double d_max = distribution->max_diameter();
  for (const auto& p : dem::lattice_insertion(
           Vec3(-R, -R, 0), Vec3(R, R, test.fill_height), *distribution, 1000000, rng,
           [&](const Vec3&x, double r) { return std::hypot(x.x(), x.y()) < R - r - 0.05 * d_max; }))
    dem.add_particle(p.x, p.radius, ids.particle);

  const auto steps_for = [&](double seconds) {
    return static_cast<long>(std::ceil(seconds / s.time_step));
  };
  const long lift_steps = steps_for((test.fill_height + 2 * d_max) / test.lift_speed);
  dem::RunControl run(dem, progress, "calibrate",
                      steps_for(test.settle_time + test.max_rest_time) + lift_steps);
  const auto advance = [&](long steps) {
    if (!run.advance(steps))
      throw dem::Interrupted();
  };
  run.set_stage("settle");
  advance(steps_for(test.settle_time));

  // Lift: the tube rises at the lift speed until its bottom clears the fill, then rests there.
  dem::WallMotionSettings lift;
  lift.kind = dem::WallMotionKind::translation;
  lift.velocity = Vec3(0, 0, test.lift_speed);
  lift.start_time = dem.time();
  lift.stop_time = dem.time() + lift_steps * s.time_step;
  dem.walls().set_motion(tube, std::make_unique<dem::RigidMeshMotion>(lift));
  run.set_stage("lift");
  advance(lift_steps);

  // Rest: run in slices until the heap stops moving.
  run.set_stage("rest");
  run.set_status(
      [&] { return "rms velocity " + std::to_string(rms_velocity(dem.particles())) + " m/s"; });
  const long slice = steps_for(0.05);
  for (long k = 0;
       k < steps_for(test.max_rest_time) && rms_velocity(dem.particles()) > test.rest_velocity;
       k += slice)
    advance(slice);

  const auto& p = dem.particles();
  std::vector<Vec3> x(p.x.begin(), p.x.begin() + static_cast<std::ptrdiff_t>(p.n_owned()));
  std::vector<double> r(p.radius.begin(),
                        p.radius.begin() + static_cast<std::ptrdiff_t>(p.n_owned()));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const HeapSlope slope = fit_heap_slope(x, r, Vec3::Zero(), 0.0, d_max);
  return {slope,        p.n_owned(), dem.removed_particles(), dem.time(), seconds,
          std::move(x), std::move(r)};
}

} // namespace beltsim::calibration
