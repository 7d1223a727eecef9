#pragma once

#include "dem/core/vec3.h"

#include <array>
#include <cstddef>
#include <vector>

namespace beltsim::dem {

// Uniform grid of cubic cells over a box, with the points of each cell stored contiguously
// (a counting sort).  Cell order is x fastest, so sorting particles by cell gives locality.
class LinkedCells
{
public:
  // Bins points[0..n) into cells of edge >= cell_size covering their bounding box.
  void build(const std::vector<Vec3>& points, std::size_t n, double cell_size);

  std::array<int, 3> dims() const { return dims_; }
  std::size_t n_cells() const { return cell_start_.size() - 1; }
  // Cell coordinates of a point, clamped to the grid.
  std::array<int, 3> coords(const Vec3& p) const;
  std::size_t index(int ix, int iy, int iz) const
  {
    return (static_cast<std::size_t>(iz) * dims_[1] + iy) * dims_[0] + ix;
  }
  std::size_t cell_of_point(std::size_t k) const { return cell_of_[k]; }
  // Points of cell c: members()[cell_begin(c) .. cell_begin(c+1)).
  std::size_t cell_begin(std::size_t c) const { return cell_start_[c]; }
  const std::vector<std::size_t>& members() const { return members_; }
  Vec3 lower() const { return lower_; }
  double cell_size() const { return size_; }

private:
  Vec3 lower_ = Vec3::Zero();
  double size_ = 1.0;
  std::array<int, 3> dims_{{1, 1, 1}};
  std::vector<std::size_t> cell_of_;
  std::vector<std::size_t> cell_start_;
  std::vector<std::size_t> members_;
};

} // namespace beltsim::dem
