#include "dem/walls/mesh_candidates.h"

#include "dem/core/parallel.h"

#include <algorithm>
#include <omp.h>

namespace beltsim::dem {

void MeshCandidates::build(const TriangleMesh& mesh, const ParticleStore& p,
                           const LinkedCells& cells, double skin)
{
  const std::size_t n = p.n_owned();
  double r_max = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    r_max = std::max(r_max, p.radius[i]);
  const double reach = r_max + skin;

  // Cell -> triangles whose inflated bounding box overlaps the cell.
  const std::size_t n_cells = cells.n_cells();
  std::vector<std::vector<int>> in_cell(n_cells);
  for (std::size_t t = 0; t < mesh.n_triangles(); ++t) {
    const auto& tr = mesh.triangle(t);
    Vec3 lo = mesh.vertex(tr[0]), hi = lo;
    for (int k = 1; k < 3; ++k) {
      lo = lo.cwiseMin(mesh.vertex(tr[k]));
      hi = hi.cwiseMax(mesh.vertex(tr[k]));
    }
    const auto a = cells.coords(lo - Vec3::Constant(reach));
    const auto b = cells.coords(hi + Vec3::Constant(reach));
    for (int z = a[2]; z <= b[2]; ++z)
      for (int y = a[1]; y <= b[1]; ++y)
        for (int x = a[0]; x <= b[0]; ++x)
          in_cell[cells.index(x, y, z)].push_back(static_cast<int>(t));
  }

  std::vector<std::vector<int>> rows(n);
#pragma omp parallel for schedule(static) num_threads(threads_for(n))
  for (std::size_t i = 0; i < n; ++i) {
    // Particles of the same cell share the cell's triangle list.
    const auto c = cells.coords(p.x[i]);
    const double cut = p.radius[i] + skin;
    for (int t : in_cell[cells.index(c[0], c[1], c[2])])
      if ((mesh.closest_point(t, p.x[i]).point - p.x[i]).squaredNorm() < cut * cut)
        rows[i].push_back(t);
  }
  offsets_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    offsets_[i + 1] = offsets_[i] + rows[i].size();
  tri_.resize(offsets_[n]);
  for (std::size_t i = 0; i < n; ++i)
    std::copy(rows[i].begin(), rows[i].end(),
              tri_.begin() + static_cast<std::ptrdiff_t>(offsets_[i]));
}

} // namespace beltsim::dem
