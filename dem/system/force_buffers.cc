#include "dem/system/force_buffers.h"

#include "dem/core/parallel.h"

namespace beltsim::dem {

void ForceBuffers::reset(int n_threads, std::size_t n)
{
  force_.resize(n_threads);
  torque_.resize(n_threads);
#pragma omp parallel for schedule(static, 1) num_threads(n_threads)
  for (int t = 0; t < n_threads; ++t) {
    // Each thread zeroes its own buffer, so its pages sit close to it.
    force_[t].assign(n, Vec3::Zero());
    torque_[t].assign(n, Vec3::Zero());
  }
}

void ForceBuffers::reduce(ParticleStore& p) const
{
  const std::size_t n = p.size();
  const int n_threads = static_cast<int>(force_.size());
#pragma omp parallel for schedule(static) num_threads(threads_for(n))
  for (std::size_t i = 0; i < n; ++i)
    for (int t = 0; t < n_threads; ++t) {
      p.force[i] += force_[t][i];
      p.torque[i] += torque_[t][i];
    }
}

} // namespace beltsim::dem
