#pragma once
// The FE belt's top face as the DEM's belt wall.  The FE surface grid is repeated by a few rows
// beyond both ends of the span, so that a particle at the periodic seam meets the belt's faces on
// both sides of it, and lowered by the datum so that the top face of the centre panel lies at
// z = 0 in the DEM (the trough and the fill are described on the top face there).

#include "dem/core/vec3.h"
#include "dem/walls/triangle_mesh.h"
#include "fem/belt_surface.h"

#include <array>
#include <cstddef>
#include <vector>

namespace beltsim::coupling {

using dem::Vec3;

class BeltWall
{
public:
  // `reference`: the FE surface of one span in its idler shape, last row the first's periodic
  // twin; the wall repeats it over `spans` idler spans of length `period`.
  BeltWall(const fem::BeltSurface& reference, double period, int spans, int overhang_rows,
           double datum_z);

  dem::TriangleMesh mesh(int material) const;
  std::size_t n_vertices() const { return reference_.size(); }
  std::size_t columns() const { return columns_; }
  std::size_t fe_rows() const { return fe_rows_; } // distinct FE surface rows over the period
  double period() const { return period_; }        // one idler span [m]
  int spans() const { return spans_; }
  double datum_z() const { return datum_z_; }
  // The FE surface column of a mesh vertex, and its x in the reference placement (the belt's
  // material coordinate; it may lie outside [0, period) in the overhang).
  std::size_t column(std::size_t v) const { return v % columns_; }
  double material_x(std::size_t v) const { return reference_[v].x(); }
  const Vec3& reference(std::size_t v) const { return reference_[v]; }

private:
  std::size_t columns_, fe_rows_;
  double period_;
  int spans_;
  double datum_z_;
  std::vector<Vec3> reference_;
  std::vector<std::array<int, 3>> triangles_;
};

} // namespace beltsim::coupling
