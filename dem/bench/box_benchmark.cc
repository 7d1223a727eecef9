#include "dem/bench/box_benchmark.h"

#include "dem/system/dem_system.h"
#include "dem/system/run_control.h"

#include <chrono>
#include <omp.h>

namespace beltsim::dem {

BoxBenchmarkResult run_box_benchmark(const BoxBenchmarkSettings& s, std::ostream* progress)
{
  const int threads = s.threads > 0 ? s.threads : omp_get_num_procs();
  omp_set_num_threads(threads);

  DemSettings settings;
  settings.time_step = 1e-5;
  settings.skin = 5e-4;
  settings.gravity = Vec3(0, 0, -9.81);
  MaterialTable materials;
  PairProperties pair;
  pair.restitution = 0.5;
  pair.friction = 0.5;
  materials.add({"glass", 5e7, 0.3, 2590.0}, pair);
  DemSystem dem(settings, materials);
  const double box = 0.1;
  if (s.make_decomposition)
    dem.set_decomposition(s.make_decomposition(0.0, box, false));
  dem.walls().add_plane({Vec3::Zero(), Vec3::UnitZ(), 0, Vec3::Zero()});
  dem.walls().add_plane({Vec3::Zero(), Vec3::UnitX(), 0, Vec3::Zero()});
  dem.walls().add_plane({Vec3(box, 0, 0), -Vec3::UnitX(), 0, Vec3::Zero()});
  dem.walls().add_plane({Vec3::Zero(), Vec3::UnitY(), 0, Vec3::Zero()});
  dem.walls().add_plane({Vec3(0, 0.1, 0), -Vec3::UnitY(), 0, Vec3::Zero()});
  // LIGGGHTS "lattice sc 0.0052" + "create_atoms" in [0.003, 0.097]^2 x [0.003, 0.29]: the
  // lattice points k * 5.2 mm inside that block, 18 x 18 x 55.
  const double a = 0.0052;
  for (int k = 1; k * a <= 0.29; ++k)
    for (int j = 1; j * a <= 0.097; ++j)
      for (int i = 1; i * a <= 0.097; ++i)
        dem.add_particle(Vec3(i * a, j * a, k * a), 0.0025, 0);

  RunControl run(dem, progress, "bench", s.settle_steps + s.timed_steps);
  run.set_stage("settle");
  if (!run.advance(s.settle_steps))
    throw Interrupted();
  run.set_stage("timed");
  const DomainDecomposition* domain = dem.decomposition();
  const double comm_before = domain ? domain->communication_seconds() : 0.0;
  const auto start = std::chrono::steady_clock::now();
  if (!run.advance(s.timed_steps))
    throw Interrupted();
  // Over the ranks: the slowest rank's time, the mean communication time, the totals.
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  double comm = domain ? domain->communication_seconds() - comm_before : 0.0;
  const int ranks = domain ? domain->ranks() : 1;
  if (dem.distributed()) {
    domain->max({&seconds, 1});
    domain->sum({&comm, 1});
  }
  const double kinetic = dem.kinetic_energy();
  const DemSystem::Totals totals = dem.totals_over_ranks();
  return {totals.particles,
          threads,
          ranks,
          s.timed_steps,
          seconds,
          static_cast<double>(totals.particles) * static_cast<double>(s.timed_steps) / seconds,
          kinetic,
          static_cast<double>(totals.ghosts) / static_cast<double>(totals.particles),
          comm / ranks / static_cast<double>(s.timed_steps)};
}

} // namespace beltsim::dem
