// A pressure field on the belt's top face, tabulated on a plan grid (x along
// the belt, y across), as the CLI reads it from HDF5 or a DEM bins it: the
// material load when it is not a uniform line load.
#pragma once

#include "fem/belt_loads.h"
#include "fem/belt_surface.h"

#include <vector>

namespace beltsim::fem {

struct PressureField
{
  std::vector<double> x;        // m, strictly increasing, along the belt (idler at x = 0)
  std::vector<double> y;        // m, strictly increasing, across in plan (centre line y = 0)
  std::vector<double> pressure; // Pa, row-major x.size() x y.size(); > 0 pushes on the belt

  // Throws std::invalid_argument naming what is wrong with the table.
  void check() const;
  // Bilinear in the grid cell holding (x, y); throws std::out_of_range outside the grid.
  double at(double x, double y) const;
};

// Vertex forces of the field pushing normal to the surface, evaluated at the
// vertices' plan positions: pressure_loads of the interpolated values.  Give
// the reference surface (BeltSpan::reference_surface()) for a linear model.
BeltLoads pressure_field_loads(const BeltSurface& surface, const PressureField& field);

} // namespace beltsim::fem
