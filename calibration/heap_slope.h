#pragma once
// The angle of repose of a conical heap, from a straight-line fit of its free
// surface: surface height against distance from the heap axis.

#include "dem/core/vec3.h"

#include <stdexcept>
#include <vector>

namespace beltsim::calibration {

/// The heap is too flat (or too small) for a slope fit: too few radial bins on its flank.
class HeapTooFlat : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

struct HeapSlope
{
  double angle;       ///< angle of repose [rad]
  double height;      ///< heap height above the floor [m]
  double fit_rms;     ///< rms deviation of the surface points from the fitted line [m]
  int surface_points; ///< radial bins used in the fit
};

/// Fits the heap around the vertical axis through `axis`.  The surface profile
/// is, per radial bin of `bin_width`, the median over `sectors` azimuthal
/// sectors of the highest particle top; the bins between 20% and 80% of the
/// profile's height enter a least-squares line z = a − ρ tan(angle), which
/// skips the rounded apex (or the plateau a short column leaves) and the toe.
/// Throws HeapTooFlat if fewer than four bins remain.
HeapSlope fit_heap_slope(const std::vector<dem::Vec3>& x, const std::vector<double>& radius,
                         const dem::Vec3& axis, double floor_z, double bin_width, int sectors = 8);

} // namespace beltsim::calibration
