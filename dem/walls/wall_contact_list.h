#pragma once

#include "dem/core/vec3.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace beltsim::dem {

// One particle-wall contact of the current step, for wall loads and sensors.
struct WallContactRecord
{
  std::size_t particle = 0; // owned index at this step
  int wall = -1;
  int triangle = -1;          // -1 for a plane
  Vec3 bary = Vec3::Zero();   // barycentric weights in the triangle
  Vec3 point = Vec3::Zero();  // contact point
  Vec3 normal = Vec3::Zero(); // unit, from the wall towards the particle
  Vec3 force = Vec3::Zero();  // force on the particle (the wall feels the opposite)
  double overlap = 0.0;
  // Where the contact sits on the unmoved, undeformed wall (so that a sensor moves with its
  // wall), and the compressive force it puts on the wall surface [N].
  Vec3 reference_point = Vec3::Zero();
  double normal_force = 0.0;
  Vec3 wall_velocity = Vec3::Zero(); // of the wall surface at the contact point [m/s]
  // F . v_rel + M_r . omega_rel [W]: the power the contact gives the particle beyond the wall's
  // own F . wall_velocity; its negative is what the contact stores or dissipates.
  double power = 0.0;
};

// The particle-wall contacts of one step, in particle order.  Each thread of the wall-contact
// loop appends to its own block and the blocks follow the threads' particle ranges, so reading
// the blocks in turn gives particle order for any thread count.  Compact rather than a slot per
// particle: the contacts are a few per cent of the particles, and the sensors walk them every
// step.
class WallContactList
{
public:
  // Makes n blocks (outside a parallel region); each thread then clears and fills its own.
  void set_blocks(int n) { blocks_.resize(static_cast<std::size_t>(n)); }
  std::vector<WallContactRecord>& block(int t)
  {
    return blocks_[static_cast<std::size_t>(t)].records;
  }

  std::size_t size() const
  {
    std::size_t n = 0;
    for (const Block& b : blocks_)
      n += b.records.size();
    return n;
  }
  template <class F>
  void for_each(F&& f) const
  {
    for (const Block& b : blocks_)
      for (const WallContactRecord& r : b.records)
        f(r);
  }

private:
  // A cache line each: the threads append at the same time.
  struct alignas(64) Block
  {
    std::vector<WallContactRecord> records;
  };
  std::vector<Block> blocks_;
};

} // namespace beltsim::dem
