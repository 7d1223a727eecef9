#include "rig/rig_geometry.h"

#include <array>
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

dem::Vec3 at_x(const Eigen::Vector2d& yz, double x)
{
  return {x, yz.x(), yz.y()};
}

} // namespace

void RigGeometry::validate() const
{
  trough.validate();
  require(trough.wing_angle > 0.0 && trough.wing_angle < 0.5 * std::numbers::pi,
          "trough/wing angle (the mean side angle) must lie in (0, 90) deg");
  require(trough.length > 0.0, "rig/length must be positive");
  require(trough.surcharge_angle < trough.wing_angle,
          "trough/surcharge angle must be below trough/wing angle so the surface stays on "
          "the sides");
}

dem::Vec3 RigGeometry::junction(Panel side) const
{
  return at_x(trough.junction(side), 0.0);
}

dem::Vec3 RigGeometry::up_side(Panel side, double beta)
{
  return at_x(trough::TroughSection::up_wing(side, beta), 0.0);
}

dem::Vec3 RigGeometry::inward_normal(Panel side, double beta)
{
  return at_x(trough::TroughSection::inward_normal(side, beta), 0.0);
}

dem::Vec3 RigGeometry::point_on_side(Panel side, double along, double x) const
{
  return at_x(trough.point_on_wing(side, along), x);
}

dem::TriangleMesh trough_mesh(const RigGeometry& g, double overhang, int material)
{
  const dem::Vec3 dx(1.0, 0.0, 0.0);
  const double top = g.trough.wing_length;
  std::vector<dem::Vec3> v;
  for (const dem::Vec3& p :
       {g.point_on_side(Panel::left_wing, top, 0.0), g.junction(Panel::left_wing),
        g.junction(Panel::right_wing), g.point_on_side(Panel::right_wing, top, 0.0)})
    for (double x : {-overhang, g.trough.length + overhang})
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

std::optional<Panel> moving_side(const RigGeometry& g, const dem::Vec3& reference_vertex)
{
  const double half_base = 0.5 * g.trough.centre_width;
  const double tolerance = 1e-9 * g.trough.centre_width;
  if (reference_vertex.y() < -half_base - tolerance)
    return Panel::left_wing;
  if (reference_vertex.y() > half_base + tolerance)
    return Panel::right_wing;
  return std::nullopt;
}

} // namespace beltsim::rig
