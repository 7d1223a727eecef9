#pragma once

#include <span>
#include <vector>

namespace beltsim::dem::mpi {

// Slab faces that give every rank the same number of particles.  `faces` are the current ones
// (ranks + 1, the outer two stay); `counts` the particles of all ranks in equal bins between the
// outer faces.  Each inner face goes where the cumulative count reaches r / ranks of the total,
// interpolated within its bin; then faces are pushed apart, in order, so that every slab is at
// least `min_width` wide (the halo: ghosts come from the adjacent slabs only).  The faces stay
// as they are if there are no particles or the domain is narrower than ranks x min_width.
std::vector<double> balanced_faces(const std::vector<double>& faces, std::span<const double> counts,
                                   double min_width);

} // namespace beltsim::dem::mpi
