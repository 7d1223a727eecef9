#include "dem/walls/triangle_mesh.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace beltsim::dem {

TriangleMesh::TriangleMesh(std::vector<Vec3> vertices, std::vector<std::array<int, 3>> triangles,
                           int material)
    : material_(material), ref_(vertices), x_(std::move(vertices)), tri_(std::move(triangles))
{
  for (const auto& t : tri_)
    for (int k : t)
      if (k < 0 || static_cast<std::size_t>(k) >= x_.size())
        throw std::invalid_argument("TriangleMesh: vertex index out of range");
  vel_.assign(x_.size(), Vec3::Zero());
  x_mark_ = x_;
  update_geometry();
  for (std::size_t t = 0; t < tri_.size(); ++t)
    if (!(area_[t] > 0.0))
      throw std::invalid_argument("TriangleMesh: degenerate triangle");
  build_topology();
}

TriangleMesh TriangleMesh::from_soup(const std::vector<std::array<Vec3, 3>>& soup, int material,
                                     double merge_tolerance)
{
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const auto& t : soup)
    for (const auto& p : t) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  const double quantum = std::max(merge_tolerance * (hi - lo).norm(), 1e-300);
  // Corners are merged when they fall into the same quantised cell.
  std::map<std::array<long long, 3>, int> index;
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
  for (const auto& t : soup) {
    std::array<int, 3> tri;
    for (int k = 0; k < 3; ++k) {
      std::array<long long, 3> q;
      for (int d = 0; d < 3; ++d)
        q[d] = std::llround((t[k][d] - lo[d]) / quantum);
      auto [it, fresh] = index.try_emplace(q, static_cast<int>(vertices.size()));
      if (fresh)
        vertices.push_back(t[k]);
      tri[k] = it->second;
    }
    triangles.push_back(tri);
  }
  return TriangleMesh(std::move(vertices), std::move(triangles), material);
}

void TriangleMesh::update_geometry()
{
  normal_.resize(tri_.size());
  area_.resize(tri_.size());
  for (std::size_t t = 0; t < tri_.size(); ++t) {
    const Vec3 c = (x_[tri_[t][1]] - x_[tri_[t][0]]).cross(x_[tri_[t][2]] - x_[tri_[t][0]]);
    area_[t] = 0.5 * c.norm();
    normal_[t] = area_[t] > 0.0 ? Vec3(c.normalized()) : Vec3::UnitZ();
  }
}

void TriangleMesh::build_topology()
{
  std::map<std::pair<int, int>, std::vector<int>> edges;
  for (std::size_t t = 0; t < tri_.size(); ++t)
    for (int e = 0; e < 3; ++e) {
      const int a = tri_[t][e], b = tri_[t][(e + 1) % 3];
      edges[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int>(t));
    }
  edge_nb_.assign(tri_.size(), {-1, -1, -1});
  for (std::size_t t = 0; t < tri_.size(); ++t)
    for (int e = 0; e < 3; ++e) {
      const int a = tri_[t][e], b = tri_[t][(e + 1) % 3];
      const auto& users = edges[{std::min(a, b), std::max(a, b)}];
      if (users.size() > 2)
        throw std::invalid_argument("TriangleMesh: an edge is shared by more than two triangles");
      for (int u : users)
        if (u != static_cast<int>(t))
          edge_nb_[t][e] = u;
    }
  vertex_nb_.assign(x_.size(), {});
  for (const auto& [e, users] : edges) {
    vertex_nb_[e.first].push_back(e.second);
    vertex_nb_[e.second].push_back(e.first);
  }
  vertex_owner_.assign(x_.size(), -1);
  for (std::size_t t = tri_.size(); t-- > 0;)
    for (int k : tri_[t])
      vertex_owner_[k] = static_cast<int>(t);
}

ClosestPoint TriangleMesh::closest_point(std::size_t t, const Vec3& p) const
{
  // Ericson, Real-Time Collision Detection (2005), Sec. 5.1.5, with the Voronoi region kept.
  const Vec3& a = x_[tri_[t][0]];
  const Vec3& b = x_[tri_[t][1]];
  const Vec3& c = x_[tri_[t][2]];
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0)
    return {a, {1, 0, 0}, TriangleFeature::vertex, 0};
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3)
    return {b, {0, 1, 0}, TriangleFeature::vertex, 1};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return {a + v * ab, {1 - v, v, 0}, TriangleFeature::edge, 0};
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6)
    return {c, {0, 0, 1}, TriangleFeature::vertex, 2};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return {a + w * ac, {1 - w, 0, w}, TriangleFeature::edge, 2};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {b + w * (c - b), {0, 1 - w, w}, TriangleFeature::edge, 1};
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return {a + v * ab + w * ac, {1 - v - w, v, w}, TriangleFeature::face, 0};
}

Vec3 TriangleMesh::velocity_at(std::size_t t, const Vec3& bary) const
{
  const auto& tr = tri_[t];
  const Vec3 v = bary[0] * vel_[tr[0]] + bary[1] * vel_[tr[1]] + bary[2] * vel_[tr[2]];
  const Vec3& n = normal_[t];
  return v + surface_velocity_ - surface_velocity_.dot(n) * n;
}

Vec3 TriangleMesh::reference_point(std::size_t t, const Vec3& bary) const
{
  const auto& tr = tri_[t];
  return bary[0] * ref_[tr[0]] + bary[1] * ref_[tr[1]] + bary[2] * ref_[tr[2]];
}

void TriangleMesh::set_vertex_state(const std::vector<Vec3>& x, const std::vector<Vec3>& v)
{
  if (x.size() != x_.size() || v.size() != x_.size())
    throw std::invalid_argument("TriangleMesh::set_vertex_state: wrong number of vertices");
  x_ = x;
  vel_ = v;
  update_geometry();
}

double TriangleMesh::max_displacement() const
{
  double m2 = 0.0;
  for (std::size_t v = 0; v < x_.size(); ++v)
    m2 = std::max(m2, (x_[v] - x_mark_[v]).squaredNorm());
  return std::sqrt(m2);
}

} // namespace beltsim::dem
