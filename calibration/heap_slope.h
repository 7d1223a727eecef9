#pragma once
// The angle of repose of a conical heap, from a straight-line fit of its free
// surface: surface height against distance from the heap axis.

#include "dem/core/vec3.h"

#include <vector>

namespace beltsim::calibration {

struct HeapSlope {
  double angle;        ///< angle of repose [rad]
  double height;       ///< heap height above the floor [m]
  double fit_rms;      ///< rms deviation of the surface points from the fitted line [m]
  int surface_points;  ///< points used in the fit
};

/// Fits the heap around the vertical axis through `axis`.  The surface is the
/// highest particle top in each of `sectors` azimuthal sectors × radial bins of
/// `bin_width`; points between 20% and 80% of the heap height enter a
/// least-squares line z = a − ρ tan(angle), which skips the rounded apex and
/// the toe.  Throws std::runtime_error if fewer than six points remain.
HeapSlope fit_heap_slope(const std::vector<dem::Vec3> &x, const std::vector<double> &radius,
                         const dem::Vec3 &axis, double floor_z, double bin_width, int sectors = 8);

} // namespace beltsim::calibration
