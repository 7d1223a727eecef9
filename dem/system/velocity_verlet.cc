#include "dem/system/velocity_verlet.h"

#include "dem/core/parallel.h"

namespace beltsim::dem {

namespace {

inline void kick(ParticleStore& p, std::size_t i, double half_dt, bool rotate)
{
  p.v[i] += (half_dt / p.mass[i]) * p.force[i];
  if (rotate)
    p.omega[i] += (half_dt / p.inertia[i]) * p.torque[i];
}

} // namespace

void velocity_verlet_first_half(ParticleStore& p, double dt, bool rotate)
{
  // Kick and drift in one pass over memory.
  const std::size_t n = p.n_owned();
#pragma omp parallel for schedule(static) num_threads(threads_for(n))
  for (std::size_t i = 0; i < n; ++i) {
    kick(p, i, 0.5 * dt, rotate);
    p.x[i] += dt * p.v[i];
  }
}

void velocity_verlet_second_half(ParticleStore& p, double dt, bool rotate, const Vec3& gravity)
{
  const std::size_t n = p.n_owned();
#pragma omp parallel for schedule(static) num_threads(threads_for(n))
  for (std::size_t i = 0; i < n; ++i) {
    p.force[i] += p.mass[i] * gravity;
    kick(p, i, 0.5 * dt, rotate);
  }
}

} // namespace beltsim::dem
