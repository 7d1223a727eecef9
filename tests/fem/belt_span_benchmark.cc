// Timings of the default span for docs/fem.md (not a test: timings on a shared
// 2-core CI machine are no pass/fail criterion).
//   build-fem/tests/fem/belt_span_benchmark [surface spacing in m, default 0.006]
#include "fem/belt_span.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <deal.II/base/mpi.h>

int main(int argc, char** argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  using namespace beltsim::fem;
  BeltSpanParameters p;
  p.load.line_load = 300;
  p.surface.spacing = argc > 1 ? std::atof(argv[1]) : 0.006;
  p.contact = ContactModel::bilateral; // one factorisation: time it alone

  // CPU time as well: on a loaded shared machine wall time overstates the cost.
  const std::clock_t cpu_start = std::clock();
  const auto start = std::chrono::steady_clock::now();
  BeltSpan span(p);
  const double setup_cpu = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  const double setup =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("DoFs %zu, surface vertices %zu, construction %.3f s (CPU %.3f s)\n", span.n_dofs(),
              span.surface().n_vertices(), setup, setup_cpu);
  std::printf("assemble %.3f s, factorise %.3f s (CPU %.3f s)\n", span.timings().assemble_s,
              span.timings().factorize_s, span.timings().factorize_cpu_s);

  const BeltLoads loads = uniform_traction_loads(span.surface(), {0, 0, -200});
  for (int k = 0; k < 5; ++k) {
    const std::clock_t solve_start = std::clock();
    span.solve(loads);
    const double cpu = double(std::clock() - solve_start) / CLOCKS_PER_SEC;
    const SolverTimings& t = span.timings();
    std::printf("re-solve %d: map loads %.4f s, solve %.4f s, extract surface %.4f s, "
                "CPU of the call %.4f s\n",
                k, t.map_loads_s, t.solve_s, t.extract_surface_s, cpu);
  }
}
