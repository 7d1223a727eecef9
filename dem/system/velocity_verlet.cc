#include "dem/system/velocity_verlet.h"

#include "dem/core/parallel.h"

namespace beltsim::dem {

void velocity_verlet_first_half(ParticleStore& p, double dt, bool rotate)
{
  // Kick and drift in one pass over memory.
  const std::size_t n = p.n_owned();
  const double half_dt = 0.5 * dt;
#pragma omp parallel for schedule(static) num_threads(threads_for(n))
  for (std::size_t i = 0; i < n; ++i) {
    p.v[i] += (half_dt / p.mass[i]) * p.force[i];
    if (rotate)
      p.omega[i] += (half_dt / p.inertia[i]) * p.torque[i];
    p.x[i] += dt * p.v[i];
  }
}

void velocity_verlet_second_half(ParticleStore& p, double dt, bool rotate)
{
  const std::size_t n = p.n_owned();
  const double half_dt = 0.5 * dt;
#pragma omp parallel for schedule(static) num_threads(threads_for(n))
  for (std::size_t i = 0; i < n; ++i) {
    p.v[i] += (half_dt / p.mass[i]) * p.force[i];
    if (rotate)
      p.omega[i] += (half_dt / p.inertia[i]) * p.torque[i];
  }
}

} // namespace beltsim::dem
