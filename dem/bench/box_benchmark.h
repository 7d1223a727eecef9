#pragma once

#include "dem/system/domain_decomposition.h"

#include <cstddef>
#include <iosfwd>

namespace beltsim::dem {

// The throughput case of ../shared/bench/liggghts/in.box: 17,820 spheres of 5 mm on a 5.2 mm
// simple-cubic lattice dropped into a 0.1 x 0.1 x 0.3 m box with five plane walls, Hertz-Mindlin
// with E = 5e7 Pa, nu = 0.3, e = 0.5, mu = 0.5, rho = 2590 kg/m^3, dt = 1e-5 s, skin 0.5 mm.
struct BoxBenchmarkSettings
{
  long settle_steps = 60000;
  long timed_steps = 20000;
  int threads = 0; // 0: all cores (omp_get_num_procs), per rank
  // Empty: serial.  Otherwise the box is cut into slabs along x, one per rank.
  MakeDecomposition make_decomposition;
};

// Over all ranks.
struct BoxBenchmarkResult
{
  std::size_t particles;
  int threads; // per rank
  int ranks;
  long timed_steps;
  double timed_seconds;                  // of the slowest rank
  double particle_steps_per_s;           // of the timed block, as LIGGGHTS's second "Loop time"
  double kinetic_energy;                 // at the end [J], to see that the box has settled
  double halo_fraction;                  // ghosts per owned particle at the end
  double communication_seconds_per_step; // of the timed block, mean over the ranks
};

BoxBenchmarkResult run_box_benchmark(const BoxBenchmarkSettings& s,
                                     std::ostream* progress = nullptr);

} // namespace beltsim::dem
