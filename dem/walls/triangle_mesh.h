#pragma once

#include "dem/core/vec3.h"

#include <array>
#include <memory>
#include <vector>

namespace beltsim::dem {

// Where on a triangle the closest point to a sphere centre lies.
enum class TriangleFeature
{
  face,
  edge,  // edge k joins vertices k and (k+1) % 3
  vertex // vertex k
};

struct ClosestPoint
{
  Vec3 point;
  Vec3 bary; // barycentric weights of the triangle's vertices
  TriangleFeature feature;
  int index; // edge or vertex number within the triangle
};

// A triangulated wall with shared vertices and edge/vertex topology.  Its vertices are placed by
// a MeshMotion (mesh_motion.h), rigid or deformable; each vertex carries its velocity, and the
// wall velocity at a contact is interpolated from them barycentrically.
class TriangleMesh
{
public:
  TriangleMesh(std::vector<Vec3> vertices, std::vector<std::array<int, 3>> triangles, int material);
  // Builds a mesh from a triangle soup (three corners each), merging corners closer than
  // `merge_tolerance` (relative to the mesh size).
  static TriangleMesh from_soup(const std::vector<std::array<Vec3, 3>>& soup, int material,
                                double merge_tolerance = 1e-9);

  std::size_t n_vertices() const { return x_.size(); }
  std::size_t n_triangles() const { return tri_.size(); }
  int material() const { return material_; }
  const std::array<int, 3>& triangle(std::size_t t) const { return tri_[t]; }
  const Vec3& vertex(std::size_t v) const { return x_[v]; }
  const Vec3& vertex_velocity(std::size_t v) const { return vel_[v]; }
  const Vec3& reference_vertex(std::size_t v) const { return ref_[v]; }
  const Vec3& normal(std::size_t t) const { return normal_[t]; }
  double area(std::size_t t) const { return area_[t]; }
  // Triangle across edge e of t, or -1 on a boundary edge.
  int edge_neighbour(std::size_t t, int e) const { return edge_nb_[t][e]; }
  // The lowest-numbered triangle that uses vertex v: it alone reports a vertex contact.
  int vertex_owner(std::size_t v) const { return vertex_owner_[v]; }
  // Vertices joined to v by an edge.
  const std::vector<int>& vertex_neighbours(std::size_t v) const { return vertex_nb_[v]; }

  ClosestPoint closest_point(std::size_t t, const Vec3& p) const;
  // Wall velocity at a point of triangle t with barycentric weights `bary`, including the
  // tangential part of the surface velocity.
  Vec3 velocity_at(std::size_t t, const Vec3& bary) const;
  // The same point on the reference (undeformed, unmoved) mesh.
  Vec3 reference_point(std::size_t t, const Vec3& bary) const;

  // Belt-like surface velocity (LIGGGHTS surface_vel): the mesh does not move, its surface does.
  void set_surface_velocity(const Vec3& v) { surface_velocity_ = v; }
  // Sets the current vertex positions and velocities (what a MeshMotion does).
  void set_vertex_state(const std::vector<Vec3>& x, const std::vector<Vec3>& v);
  // Largest vertex displacement since mark_positions(): the neighbour-list criterion.
  double max_displacement() const;
  void mark_positions() { x_mark_ = x_; }

private:
  void update_geometry();
  void build_topology();

  int material_;
  std::vector<Vec3> ref_, x_, vel_, x_mark_;
  std::vector<std::array<int, 3>> tri_;
  std::vector<Vec3> normal_;
  std::vector<double> area_;
  std::vector<std::array<int, 3>> edge_nb_;
  std::vector<int> vertex_owner_;
  std::vector<std::vector<int>> vertex_nb_;
  Vec3 surface_velocity_ = Vec3::Zero();
};

} // namespace beltsim::dem
