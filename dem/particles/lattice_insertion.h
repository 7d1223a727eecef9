#pragma once

#include "dem/core/vec3.h"
#include "dem/particles/size_distribution.h"

#include <functional>
#include <random>
#include <vector>

namespace beltsim::dem {

struct InsertedParticle
{
  Vec3 x;
  double radius;
};

// Places particles without overlaps on a cubic lattice of spacing 1.05 d_max inside the box
// [lower, upper], each with a drawn diameter and a random offset within its lattice cell, layer by
// layer from the bottom (lowest z first).  `accept(x, r)` may restrict the region further, e.g.
// to a trough cross-section.  Stops after max_count particles.
std::vector<InsertedParticle>
lattice_insertion(const Vec3& lower, const Vec3& upper, const SizeDistribution& sizes,
                  std::size_t max_count, std::mt19937_64& rng,
                  const std::function<bool(const Vec3&, double)>& accept = {});

} // namespace beltsim::dem
