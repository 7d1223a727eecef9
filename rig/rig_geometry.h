#pragma once
// The cross-section of the paper's oscillating test rig (Section 3, Fig. 4) and the fill that
// rests in it.  Coordinates: x along the conveyor (the DEM's periodic axis), y across, z up.
// The fixed base lies at z = 0 between the junctions y = ±base_width/2; each side is hinged at
// its junction and rises outwards at the side angle β.

#include "dem/core/vec3.h"
#include "dem/walls/triangle_mesh.h"

#include <array>
#include <optional>

namespace beltsim::rig {

enum class Side
{
  left, // y < 0
  right // y > 0
};
inline constexpr std::array<Side, 2> both_sides{{Side::left, Side::right}};
inline const char* to_string(Side s)
{
  return s == Side::left ? "left" : "right";
}
// -1 for the left side, +1 for the right: the sign of y on that side.
inline double side_sign(Side s)
{
  return s == Side::left ? -1.0 : 1.0;
}

struct RigGeometry
{
  double base_width = 0.22;     // [m]
  double side_length = 0.19;    // [m]
  double mean_side_angle = 0.0; // β₀ [rad]
  double length = 0.065;        // distance between the end walls (or the period) [m]
  bool periodic = false;        // true: periodic in x instead of end walls
  // The fill: material edge this far up each side, free surface rising at λ towards the centre.
  double loaded_side_length = 0.13; // L [m]
  double surcharge_angle = 0.0;     // λ [rad]

  void validate() const; // throws std::invalid_argument naming the offending quantity

  // Junction (hinge) of a side in the y-z plane, as a 3-D point at x = 0.
  dem::Vec3 junction(Side s) const;
  // Unit vector up the side from its junction at side angle beta.
  dem::Vec3 up_side(Side s, double beta) const;
  // Unit normal of a side at beta, pointing into the trough.
  dem::Vec3 inward_normal(Side s, double beta) const;
  // Point at distance `along` up side s (at β₀), at x.
  dem::Vec3 point_on_side(Side s, double along, double x) const;

  // Height of the shaped free surface above y: a plane through the material edge on each side
  // (L up the side) rising at λ towards the centre line (Krause-Hettler's wedge, the paper's
  // Fig. 2).
  double fill_surface_height(double y) const;
  // Whether a sphere of radius r centred at (y, z) lies inside the trough at β₀, above the base
  // and inside both sides, with its centre across no further than the top of the sides.
  bool inside_trough(double y, double z, double r) const;
  // Cross-section area of the shaped fill [m²] (trapezoid below the edges plus surcharge).
  double fill_area() const;
};

// Base and both sides at β₀ as one mesh, the sides sharing the junction edges with the base: at
// those concave edges the mesh's edge rules then leave a sphere in the corner with its two face
// contacts (separate meshes would add spurious contacts with their boundary edges).  In x it
// reaches `overhang` beyond [0, length], so that particles near the end walls or the periodic
// boundary meet faces, not mesh edges.  Vertex order: left top, left junction, right junction,
// right top, each at x = -overhang then x = length + overhang.
dem::TriangleMesh trough_mesh(const RigGeometry& g, double overhang, int material);

// The side a trough mesh vertex moves with; nullopt for the junction (hinge) vertices.
std::optional<Side> moving_side(const RigGeometry& g, const dem::Vec3& reference_vertex);

} // namespace beltsim::rig
