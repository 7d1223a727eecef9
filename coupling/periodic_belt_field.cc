#include "coupling/periodic_belt_field.h"

#include "coupling/root_mean_square.h"

#include <cmath>
#include <stdexcept>

namespace beltsim::coupling {

PeriodicBeltField::PeriodicBeltField(std::size_t rows, std::size_t columns, double period)
    : rows_(rows), columns_(columns), period_(period), u_(rows * columns, Vec3::Zero())
{
  if (rows < 4 || columns == 0 || !(period > 0.0))
    throw std::invalid_argument("PeriodicBeltField: needs at least 4 rows, a column, a period");
}

PeriodicBeltField PeriodicBeltField::from_surfaces(const fem::BeltSurface& deformed,
                                                   const fem::BeltSurface& reference, double period)
{
  if (deformed.n_vertices() != reference.n_vertices() || deformed.n_along < 5)
    throw std::invalid_argument("PeriodicBeltField: surfaces do not match");
  // The last row is the periodic twin of the first.
  PeriodicBeltField f(deformed.n_along - 1, deformed.n_across, period);
  for (std::size_t i = 0; i < f.rows_; ++i)
    for (std::size_t j = 0; j < f.columns_; ++j) {
      const std::size_t v = i * deformed.n_across + j;
      f.at(i, j) = deformed.positions[v] - reference.positions[v];
    }
  return f;
}

// Catmull-Rom through the rows around x: with t the fraction towards the next row,
// u = p1 + t (p2 - p0)/2 + t^2 (2 p0 - 5 p1 + 4 p2 - p3)/2 + t^3 (3 (p1 - p2) + p3 - p0)/2.
PeriodicBeltField::Stencil PeriodicBeltField::stencil(double x) const
{
  const double xi = (x - period_ * std::floor(x / period_)) / row_spacing();
  const long n = static_cast<long>(rows_);
  long i = static_cast<long>(std::floor(xi));
  double t = xi - static_cast<double>(i);
  if (i >= n) { // x a rounding error below the period
    i = 0;
    t = 0.0;
  }
  Stencil s;
  for (long k = 0; k < 4; ++k)
    s.rows[k] = static_cast<std::size_t>((i - 1 + k + n) % n);
  const double t2 = t * t, t3 = t2 * t;
  s.value = {0.5 * (-t + 2 * t2 - t3), 0.5 * (2 - 5 * t2 + 3 * t3), 0.5 * (t + 4 * t2 - 3 * t3),
             0.5 * (-t2 + t3)};
  const double h = row_spacing();
  s.derivative = {0.5 * (-1 + 4 * t - 3 * t2) / h, 0.5 * (-10 * t + 9 * t2) / h,
                  0.5 * (1 + 8 * t - 9 * t2) / h, 0.5 * (-2 * t + 3 * t2) / h};
  return s;
}

Vec3 PeriodicBeltField::value(const Stencil& s, std::size_t column) const
{
  Vec3 u = Vec3::Zero();
  for (int k = 0; k < 4; ++k)
    u += s.value[k] * at(s.rows[k], column);
  return u;
}

Vec3 PeriodicBeltField::x_derivative(const Stencil& s, std::size_t column) const
{
  Vec3 u = Vec3::Zero();
  for (int k = 0; k < 4; ++k)
    u += s.derivative[k] * at(s.rows[k], column);
  return u;
}

PeriodicBeltField PeriodicBeltField::blended(const PeriodicBeltField& other, double s) const
{
  if (other.u_.size() != u_.size())
    throw std::invalid_argument("PeriodicBeltField: blending fields of different grids");
  PeriodicBeltField out = *this;
  for (std::size_t k = 0; k < u_.size(); ++k)
    out.u_[k] += s * (other.u_[k] - u_[k]);
  return out;
}

double PeriodicBeltField::rms() const
{
  return coupling::rms(u_);
}

double PeriodicBeltField::rms_difference(const PeriodicBeltField& other) const
{
  return coupling::rms_difference(u_, other.u_);
}

std::vector<double> PeriodicBeltField::flat() const
{
  std::vector<double> out;
  out.reserve(3 * u_.size());
  for (const Vec3& u : u_)
    out.insert(out.end(), {u.x(), u.y(), u.z()});
  return out;
}

void PeriodicBeltField::set_flat(const std::vector<double>& values)
{
  if (values.size() != 3 * u_.size())
    throw std::invalid_argument("PeriodicBeltField::set_flat: wrong size");
  for (std::size_t k = 0; k < u_.size(); ++k)
    u_[k] = Vec3(values[3 * k], values[3 * k + 1], values[3 * k + 2]);
}

} // namespace beltsim::coupling
