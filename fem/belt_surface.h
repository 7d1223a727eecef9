// The deformed top surface of the belt span, as the DEM walls consume it.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

namespace beltsim::fem {

// A structured triangle mesh of the top face: vertex (i, j) has index
// i * n_across + j, i along the belt (x = 0 .. a), j across (left edge to
// right edge).  Its density is independent of the FE mesh.
struct BeltSurface
{
  std::vector<Eigen::Vector3d> positions;  // m, deformed
  std::vector<Eigen::Vector3d> velocities; // m/s, belt speed along the deformed surface
  // Counter-clockwise seen from the carried material: normals point into the trough.
  std::vector<std::array<std::size_t, 3>> triangles;
  std::size_t n_along = 0, n_across = 0;

  std::size_t n_vertices() const { return positions.size(); }
};

// Vertex grid resolution of a BeltSurface; fold lines are always vertex lines.
struct SurfaceResolution
{
  double spacing = 0.01; // m, target vertex spacing along and across
};

} // namespace beltsim::fem
