#include "dem/neighbour/linked_cells.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace beltsim::dem {

void LinkedCells::build(const std::vector<Vec3>& points, std::size_t n, double cell_size)
{
  if (!(cell_size > 0.0))
    throw std::invalid_argument("LinkedCells: cell size must be positive");
  Vec3 lo = Vec3::Constant(0.0), hi = Vec3::Constant(0.0);
  if (n > 0) {
    lo = hi = points[0];
    for (std::size_t k = 1; k < n; ++k) {
      lo = lo.cwiseMin(points[k]);
      hi = hi.cwiseMax(points[k]);
    }
  }
  size_ = cell_size;
  lower_ = lo;
  // Cap the grid so that a stray particle cannot allocate billions of cells.
  const double max_cells_per_axis = 4096.0;
  for (int d = 0; d < 3; ++d) {
    const double extent = hi[d] - lo[d];
    dims_[d] = static_cast<int>(std::min(max_cells_per_axis, std::floor(extent / size_) + 1.0));
  }
  const std::size_t cells = static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];
  cell_of_.resize(n);
  cell_start_.assign(cells + 1, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const auto c = coords(points[k]);
    cell_of_[k] = index(c[0], c[1], c[2]);
    ++cell_start_[cell_of_[k] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c)
    cell_start_[c + 1] += cell_start_[c];
  members_.resize(n);
  std::vector<std::size_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t k = 0; k < n; ++k)
    members_[fill[cell_of_[k]]++] = k;
}

std::array<int, 3> LinkedCells::coords(const Vec3& p) const
{
  std::array<int, 3> c;
  for (int d = 0; d < 3; ++d)
    c[d] = std::clamp(static_cast<int>(std::floor((p[d] - lower_[d]) / size_)), 0, dims_[d] - 1);
  return c;
}

} // namespace beltsim::dem
