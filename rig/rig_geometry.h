#pragma once
// The paper's oscillating test rig (Section 3, Fig. 4): the trough cross-section of every command
// (trough/trough_section.h) in 3-D, the fixed base its centre panel and the two sides its wings,
// each hinged at its junction and rising outwards at the side angle β.  Coordinates: x along the
// conveyor (the DEM's periodic axis), y across, z up.

#include "dem/core/vec3.h"
#include "dem/walls/triangle_mesh.h"
#include "trough/trough_section.h"

#include <optional>

namespace beltsim::rig {

using trough::both_wings;
using trough::Panel;

struct RigGeometry
{
  // The cross-section at the mean side angle β₀ = trough.wing_angle, with the fill; its length
  // is the distance between the end walls (or the period).
  trough::TroughSection trough;
  bool periodic = false; // true: periodic in x instead of end walls

  void validate() const; // throws std::invalid_argument naming the offending quantity

  // The cross-section's points and directions of a side (a wing) as 3-D vectors at x = 0.
  dem::Vec3 junction(Panel side) const;
  static dem::Vec3 up_side(Panel side, double beta);
  static dem::Vec3 inward_normal(Panel side, double beta);
  // Point at distance `along` up a side (at β₀), at x.
  dem::Vec3 point_on_side(Panel side, double along, double x) const;
};

// Base and both sides at β₀ as one mesh, the sides sharing the junction edges with the base: at
// those concave edges the mesh's edge rules then leave a sphere in the corner with its two face
// contacts (separate meshes would add spurious contacts with their boundary edges).  In x it
// reaches `overhang` beyond [0, length], so that particles near the end walls or the periodic
// boundary meet faces, not mesh edges.  Vertex order: left top, left junction, right junction,
// right top, each at x = -overhang then x = length + overhang.
dem::TriangleMesh trough_mesh(const RigGeometry& g, double overhang, int material);

// The side a trough mesh vertex moves with; nullopt for the junction (hinge) vertices.
std::optional<Panel> moving_side(const RigGeometry& g, const dem::Vec3& reference_vertex);

} // namespace beltsim::rig
