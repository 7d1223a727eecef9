#include "dem/walls/mesh_contact.h"

#include <cmath>

namespace beltsim::dem {

namespace {

// Relative tolerance of the Voronoi tests, so that a centre exactly above a shared edge or vertex
// is accepted (and then merged) rather than rejected by both triangles.
constexpr double voronoi_tolerance = 1e-9;

bool edge_contact_counts(const TriangleMesh& mesh, int t, int e, const Vec3& c, const Vec3& p)
{
  const int nb = mesh.edge_neighbour(t, e);
  if (nb < 0)
    return true; // a boundary edge, e.g. the edge of a belt strip
  if (nb < t)
    return false; // the neighbour reports it
  // In-plane direction of the neighbour, perpendicular to the edge and pointing into it.
  const auto& tr = mesh.triangle(t);
  const Vec3& a = mesh.vertex(tr[e]);
  const Vec3 edge = (mesh.vertex(tr[(e + 1) % 3]) - a).normalized();
  const auto& ntr = mesh.triangle(nb);
  int third = ntr[0];
  for (int k : ntr)
    if (k != tr[e] && k != tr[(e + 1) % 3])
      third = k;
  Vec3 into = mesh.vertex(third) - a;
  into -= into.dot(edge) * edge;
  const Vec3 d = c - p;
  return d.dot(into) <= voronoi_tolerance * d.norm() * into.norm();
}

bool vertex_contact_counts(const TriangleMesh& mesh, int t, int vertex, const Vec3& c)
{
  if (mesh.vertex_owner(vertex) != t)
    return false;
  const Vec3& v = mesh.vertex(vertex);
  const Vec3 d = c - v;
  for (int w : mesh.vertex_neighbours(vertex)) {
    const Vec3 e = mesh.vertex(w) - v;
    if (d.dot(e) > voronoi_tolerance * d.norm() * e.norm())
      return false;
  }
  return true;
}

} // namespace

int find_mesh_contacts(const TriangleMesh& mesh, const int* candidates, std::size_t n_candidates,
                       const Vec3& c, double r, MeshContact* out, int max_out)
{
  int n = 0;
  for (std::size_t k = 0; k < n_candidates && n < max_out; ++k) {
    const int t = candidates[k];
    const ClosestPoint cp = mesh.closest_point(t, c);
    const Vec3 d = c - cp.point;
    const double dist2 = d.squaredNorm();
    if (dist2 >= r * r)
      continue;
    if (cp.feature == TriangleFeature::edge && !edge_contact_counts(mesh, t, cp.index, c, cp.point))
      continue;
    if (cp.feature == TriangleFeature::vertex &&
        !vertex_contact_counts(mesh, t, mesh.triangle(t)[cp.index], c))
      continue;
    bool duplicate = false;
    for (int m = 0; m < n; ++m)
      duplicate = duplicate || (out[m].point - cp.point).squaredNorm() < 1e-18 * r * r;
    if (duplicate)
      continue;
    const double dist = std::sqrt(dist2);
    // A centre on the surface itself has no direction: use the face normal.
    const Vec3 normal = dist > 1e-12 * r ? Vec3(d / dist) : mesh.normal(t);
    out[n++] = {t, cp.point, cp.bary, normal, r - dist};
  }
  return n;
}

} // namespace beltsim::dem
