#include "fem/pressure_field.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace beltsim::fem {
namespace {

void check_axis(const std::vector<double>& axis, const char* name)
{
  if (axis.size() < 2)
    throw std::invalid_argument(std::string("pressure field: ") + name + " needs 2 or more points");
  for (std::size_t k = 1; k < axis.size(); ++k)
    if (!(axis[k] > axis[k - 1]))
      throw std::invalid_argument(std::string("pressure field: ") + name +
                                  " must be strictly increasing");
}

// Cell k with axis[k] <= v <= axis[k + 1] and the unit coordinate in it.  A
// point off the grid by round-off (1e-9 of its extent) belongs to the end cell.
std::pair<std::size_t, double> locate(const std::vector<double>& axis, double v, const char* name)
{
  const double slack = 1e-9 * (axis.back() - axis.front());
  if (v < axis.front() - slack || v > axis.back() + slack)
    throw std::out_of_range(std::string("pressure field: ") + name + " = " + std::to_string(v) +
                            " m is outside the grid [" + std::to_string(axis.front()) + ", " +
                            std::to_string(axis.back()) + "] m");
  const std::size_t upper = std::upper_bound(axis.begin(), axis.end(), v) - axis.begin();
  const std::size_t k = std::clamp<std::size_t>(upper, 1, axis.size() - 1) - 1;
  const double t = (v - axis[k]) / (axis[k + 1] - axis[k]);
  return {k, std::clamp(t, 0.0, 1.0)};
}

} // namespace

void PressureField::check() const
{
  check_axis(x, "x");
  check_axis(y, "y");
  if (pressure.size() != x.size() * y.size())
    throw std::invalid_argument("pressure field: " + std::to_string(pressure.size()) +
                                " pressures for a grid of " + std::to_string(x.size()) + " x " +
                                std::to_string(y.size()));
  for (double p : pressure)
    if (!std::isfinite(p))
      throw std::invalid_argument("pressure field: pressures must be finite");
}

double PressureField::at(double px, double py) const
{
  const auto [i, u] = locate(x, px, "x");
  const auto [j, v] = locate(y, py, "y");
  const auto p = [&](std::size_t a, std::size_t b) { return pressure[a * y.size() + b]; };
  return (1 - u) * ((1 - v) * p(i, j) + v * p(i, j + 1)) +
         u * ((1 - v) * p(i + 1, j) + v * p(i + 1, j + 1));
}

BeltLoads pressure_field_loads(const BeltSurface& surface, const PressureField& field)
{
  std::vector<double> pressure;
  pressure.reserve(surface.n_vertices());
  for (const Eigen::Vector3d& position : surface.positions)
    pressure.push_back(field.at(position.x(), position.y()));
  return pressure_loads(surface, pressure);
}

} // namespace beltsim::fem
