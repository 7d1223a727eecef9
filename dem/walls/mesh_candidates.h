#pragma once

#include "dem/neighbour/linked_cells.h"
#include "dem/particles/particle_store.h"
#include "dem/walls/triangle_mesh.h"

#include <vector>

namespace beltsim::dem {

// For each owned particle, the triangles of one mesh within its radius plus the skin: the wall
// counterpart of the Verlet list, rebuilt with it.  Triangles are binned into the particles'
// linked cells, so the cost is linear in particles plus triangles.
class MeshCandidates
{
public:
  void build(const TriangleMesh& mesh, const ParticleStore& p, const LinkedCells& cells,
             double skin);
  const int* row(std::size_t i) const { return tri_.data() + offsets_[i]; }
  std::size_t row_size(std::size_t i) const { return offsets_[i + 1] - offsets_[i]; }

private:
  std::vector<std::size_t> offsets_;
  std::vector<int> tri_;
};

} // namespace beltsim::dem
