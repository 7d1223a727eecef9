#pragma once

#include "dem/core/vec3.h"
#include "dem/particles/particle_store.h"

#include <vector>

namespace beltsim::dem {

// Thread-private force and torque accumulators.  Each thread adds its pairs' forces to its own
// arrays and reduce() sums them in thread order, so a run is race-free and bit-reproducible for
// a given thread count (not across thread counts: the summation order changes).
//
// zero() and reduce() are called inside the force loop's parallel region, so one step of
// particle contacts costs one fork/join.
class ForceBuffers
{
public:
  // Sizes the buffers of n_threads threads for n particles (outside a parallel region).
  void resize(int n_threads, std::size_t n);
  // Zeroes the calling thread's buffers.
  void zero(int thread);
  std::vector<Vec3>& force(int thread) { return force_[thread]; }
  std::vector<Vec3>& torque(int thread) { return torque_[thread]; }
  // Work-shared loop (call from every thread of the region, after a barrier): adds the buffers
  // into p.force and p.torque.
  void reduce(ParticleStore& p) const;

private:
  std::vector<std::vector<Vec3>> force_, torque_;
};

} // namespace beltsim::dem
