#pragma once

#include "dem/core/vec3.h"
#include "dem/particles/lattice_insertion.h"
#include "dem/particles/size_distribution.h"

#include <functional>
#include <random>
#include <vector>

namespace beltsim::dem {

// Random sequential insertion of non-overlapping spheres in the box [lower, upper], as
// LIGGGHTS's insert/pack: it aims at the count that fills `solid_fraction` of the accepted
// volume, each particle with a drawn diameter tried at up to 50 uniformly random positions.
// `accept(x, r)` restricts the region (e.g. to a trough, or to keep spheres inside the box);
// the accepted volume is the volume of centres it accepts for the largest radius, estimated by
// sampling.  Random insertion jams near a solid fraction of 0.38, so the count reached may be
// lower than aimed at.  For a given rng state the result is always the same.
std::vector<InsertedParticle>
random_insertion(const Vec3& lower, const Vec3& upper, const SizeDistribution& sizes,
                 double solid_fraction, std::mt19937_64& rng,
                 const std::function<bool(const Vec3&, double)>& accept = {});

} // namespace beltsim::dem
