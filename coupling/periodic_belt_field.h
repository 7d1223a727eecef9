#pragma once
// The lab-frame displacement of the belt's top face over one idler span, periodic along the
// conveyor: what the FE solved, readable at any x.  Catmull-Rom interpolation along x keeps the
// slope continuous, so the belt-frame wave (whose vertex velocity is v du/dx) does not jerk at the
// FE surface rows.

#include "dem/core/vec3.h"
#include "fem/belt_surface.h"

#include <array>
#include <cstddef>
#include <vector>

namespace beltsim::coupling {

using dem::Vec3;

class PeriodicBeltField
{
public:
  PeriodicBeltField() = default;
  // Zero displacement on `rows` x `columns` grid points over the period [m].
  PeriodicBeltField(std::size_t rows, std::size_t columns, double period);
  // deformed - reference of an FE surface whose last row is the first's periodic twin.
  static PeriodicBeltField from_surfaces(const fem::BeltSurface& deformed,
                                         const fem::BeltSurface& reference, double period);

  std::size_t rows() const { return rows_; }
  std::size_t columns() const { return columns_; }
  double period() const { return period_; }
  double row_spacing() const { return period_ / static_cast<double>(rows_); }

  Vec3& at(std::size_t row, std::size_t column) { return u_[row * columns_ + column]; }
  const Vec3& at(std::size_t row, std::size_t column) const { return u_[row * columns_ + column]; }
  // The four rows around x and their Catmull-Rom weights for the value and the x-derivative:
  // the same for every column, so a caller placing a whole row computes them once.
  struct Stencil
  {
    std::array<std::size_t, 4> rows;
    std::array<double, 4> value, derivative;
  };
  Stencil stencil(double x) const;
  Vec3 value(const Stencil& s, std::size_t column) const;
  Vec3 x_derivative(const Stencil& s, std::size_t column) const;
  // At any x (wrapped into the period), on a column of the grid [m], and its x-derivative [-].
  Vec3 value(double x, std::size_t column) const { return value(stencil(x), column); }
  Vec3 x_derivative(double x, std::size_t column) const { return x_derivative(stencil(x), column); }

  // this + s (other - this), and the root-mean-square of all grid values [m].
  PeriodicBeltField blended(const PeriodicBeltField& other, double s) const;
  double rms() const;
  // Root-mean-square of (this - other) [m].
  double rms_difference(const PeriodicBeltField& other) const;
  // The grid values as one flat vector (rows, then columns, then x y z), for relaxation.
  std::vector<double> flat() const;
  void set_flat(const std::vector<double>& values);

private:
  std::size_t rows_ = 0, columns_ = 0;
  double period_ = 0.0;
  std::vector<Vec3> u_;
};

} // namespace beltsim::coupling
