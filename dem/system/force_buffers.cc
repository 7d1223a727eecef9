#include "dem/system/force_buffers.h"

#include <algorithm>

namespace beltsim::dem {

void ForceBuffers::resize(int n_threads, std::size_t n)
{
  force_.resize(n_threads);
  torque_.resize(n_threads);
  for (int t = 0; t < n_threads; ++t) {
    force_[t].resize(n);
    torque_[t].resize(n);
  }
}

void ForceBuffers::zero(int thread)
{
  // Each thread zeroes its own buffer, so its pages sit close to it.
  std::fill(force_[thread].begin(), force_[thread].end(), Vec3::Zero());
  std::fill(torque_[thread].begin(), torque_[thread].end(), Vec3::Zero());
}

void ForceBuffers::reduce(ParticleStore& p) const
{
  const std::size_t n = p.size();
  const int n_threads = static_cast<int>(force_.size());
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    for (int t = 0; t < n_threads; ++t) {
      p.force[i] += force_[t][i];
      p.torque[i] += torque_[t][i];
    }
}

} // namespace beltsim::dem
