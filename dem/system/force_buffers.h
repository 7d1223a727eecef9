#pragma once

#include "dem/core/vec3.h"
#include "dem/neighbour/verlet_list.h"
#include "dem/particles/particle_store.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace beltsim::dem {

// Race-free force accumulation for the half Verlet list on several threads.
//
// Thread t owns the rows [begin(t), end(t)), cut so that every thread has about the same work.
// Because every listed partner j is above its row i, a thread writes p.force directly for j inside
// its own rows and spills only the j above them (in cell order, a thin layer of the next thread's
// rows, plus the ghosts) into a private buffer.  After the loop each thread adds the spills of the
// threads before it, in thread order, to its own rows.  Zeroing and reducing thus cost O(n) in
// total instead of O(n × threads), and a run is bit-reproducible for a given thread count (not
// across thread counts: the summation order changes).
//
// All calls but setup() are made inside the force loop's parallel region, so one step of particle
// contacts costs one fork/join.
class ForceBuffers
{
public:
  // Partitions the list's rows among n_threads threads (outside a parallel region).  The
  // partition is recomputed only when the list was rebuilt or the thread count changed.
  void setup(int n_threads, const VerletList& list, const ParticleStore& p);

  std::size_t begin(int t) const { return row_begin_[t]; }
  std::size_t end(int t) const { return row_begin_[t + 1]; }

  // Zeroes thread t's rows of p.force and p.torque and its spill window.
  void start(int t, ParticleStore& p);
  // Where thread t accumulates the force and torque on particle j (j >= begin(t)).
  Vec3& force(int t, std::size_t j, ParticleStore& p)
  {
    return j < end(t) ? p.force[j] : spill_[t].force[j - end(t)];
  }
  Vec3& torque(int t, std::size_t j, ParticleStore& p)
  {
    return j < end(t) ? p.torque[j] : spill_[t].torque[j - end(t)];
  }
  // Call from every thread after a barrier: adds earlier threads' spills to thread t's rows and
  // fills thread t's share of the ghost slots.
  void finish(int t, ParticleStore& p) const;

private:
  struct Spill
  {
    std::vector<Vec3> force, torque; // index j - end(t), for j in [end(t), p.size())
    std::size_t owned_top = 0;       // one past the highest owned j written, less end(t)
  };
  std::vector<std::size_t> row_begin_;
  std::vector<Spill> spill_;
  std::size_t n_owned_ = 0, n_ = 0;
  std::uint64_t list_build_ = 0;
};

} // namespace beltsim::dem
