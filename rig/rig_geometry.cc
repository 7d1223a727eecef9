#include "rig/rig_geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace beltsim::rig {
namespace {

void require(bool ok, const std::string& message)
{
  if (!ok)
    throw std::invalid_argument(message);
}

} // namespace

void RigGeometry::validate() const
{
  require(base_width > 0.0, "trough/centre width must be positive");
  require(side_length > 0.0, "trough/wing length must be positive");
  require(mean_side_angle > 0.0 && mean_side_angle < 0.5 * std::numbers::pi,
          "trough/wing angle (the mean side angle) must lie in (0, 90) deg");
  require(length > 0.0, "rig/length must be positive");
  require(loaded_side_length > 0.0 && loaded_side_length <= side_length,
          "trough/loaded wing length must lie in (0, trough/wing length]");
  require(surcharge_angle >= 0.0 && surcharge_angle < mean_side_angle,
          "trough/surcharge angle must be below trough/wing angle so the surface stays on "
          "the sides");
}

dem::Vec3 RigGeometry::junction(Side s) const
{
  return {0.0, side_sign(s) * 0.5 * base_width, 0.0};
}

dem::Vec3 RigGeometry::up_side(Side s, double beta) const
{
  return {0.0, side_sign(s) * std::cos(beta), std::sin(beta)};
}

dem::Vec3 RigGeometry::inward_normal(Side s, double beta) const
{
  return {0.0, -side_sign(s) * std::sin(beta), std::cos(beta)};
}

dem::Vec3 RigGeometry::point_on_side(Side s, double along, double x) const
{
  return junction(s) + along * up_side(s, mean_side_angle) + dem::Vec3(x, 0.0, 0.0);
}

double RigGeometry::fill_surface_height(double y) const
{
  // Edge at (y_e, z_e) = (b/2 + L cos β₀, L sin β₀); z = z_e + (y_e - |y|) tan λ.
  const double y_edge = 0.5 * base_width + loaded_side_length * std::cos(mean_side_angle);
  const double z_edge = loaded_side_length * std::sin(mean_side_angle);
  return z_edge + (y_edge - std::abs(y)) * std::tan(surcharge_angle);
}

bool RigGeometry::inside_trough(double y, double z, double r) const
{
  if (z < r)
    return false;
  const double y_top = 0.5 * base_width + side_length * std::cos(mean_side_angle);
  if (std::abs(y) > y_top)
    return false;
  for (Side s : both_sides) {
    const dem::Vec3 p(0.0, y, z);
    if ((p - junction(s)).dot(inward_normal(s, mean_side_angle)) < r)
      return false;
  }
  return true;
}

double RigGeometry::fill_area() const
{
  const double y_edge = 0.5 * base_width + loaded_side_length * std::cos(mean_side_angle);
  const double z_edge = loaded_side_length * std::sin(mean_side_angle);
  const double below_edges = 0.5 * (base_width + 2.0 * y_edge) * z_edge;
  const double surcharge = y_edge * y_edge * std::tan(surcharge_angle); // two triangles
  return below_edges + surcharge;
}

dem::TriangleMesh trough_mesh(const RigGeometry& g, double overhang, int material)
{
  const dem::Vec3 dx(1.0, 0.0, 0.0);
  std::vector<dem::Vec3> v;
  for (const dem::Vec3& p :
       {g.point_on_side(Side::left, g.side_length, 0.0), g.junction(Side::left),
        g.junction(Side::right), g.point_on_side(Side::right, g.side_length, 0.0)})
    for (double x : {-overhang, g.length + overhang})
      v.push_back(p + x * dx);
  // Three quads (left side, base, right side) between consecutive vertex pairs; mesh contacts
  // are two-sided, so the winding does not matter.
  std::vector<std::array<int, 3>> t;
  for (int q = 0; q < 3; ++q) {
    const int a = 2 * q, b = 2 * q + 1, c = 2 * q + 3, d = 2 * q + 2;
    t.push_back({a, b, c});
    t.push_back({a, c, d});
  }
  return dem::TriangleMesh(std::move(v), std::move(t), material);
}

std::optional<Side> moving_side(const RigGeometry& g, const dem::Vec3& reference_vertex)
{
  const double tolerance = 1e-9 * g.base_width;
  if (reference_vertex.y() < -0.5 * g.base_width - tolerance)
    return Side::left;
  if (reference_vertex.y() > 0.5 * g.base_width + tolerance)
    return Side::right;
  return std::nullopt;
}

} // namespace beltsim::rig
