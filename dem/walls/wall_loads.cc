#include "dem/walls/wall_loads.h"

namespace beltsim::dem {

WallLoads::WallLoads(std::size_t n_triangles, std::size_t n_vertices)
    : tri_(n_triangles, Vec3::Zero()), vert_(n_vertices, Vec3::Zero()), sum_tri_(tri_),
      sum_vert_(vert_), avg_tri_(tri_), avg_vert_(vert_)
{
}

void WallLoads::begin_step()
{
  std::fill(tri_.begin(), tri_.end(), Vec3::Zero());
  std::fill(vert_.begin(), vert_.end(), Vec3::Zero());
}

void WallLoads::add(const TriangleMesh& mesh, int triangle, const Vec3& bary,
                    const Vec3& force_on_wall)
{
  tri_[triangle] += force_on_wall;
  const auto& t = mesh.triangle(triangle);
  for (int k = 0; k < 3; ++k)
    vert_[t[k]] += bary[k] * force_on_wall;
}

void WallLoads::end_step(double time, double dt)
{
  // Time-weighted, so that a window spanning a time step change stays a true mean.
  for (std::size_t t = 0; t < tri_.size(); ++t)
    sum_tri_[t] += dt * tri_[t];
  for (std::size_t v = 0; v < vert_.size(); ++v)
    sum_vert_[v] += dt * vert_[v];
  sum_time_ += dt;
  now_ = time;
  if (window_ > 0.0 && sum_time_ >= window_ * (1.0 - 1e-9)) {
    publish();
    reset_average();
  } else if (window_ == 0.0) {
    publish();
  }
}

void WallLoads::publish()
{
  if (sum_time_ <= 0.0)
    return;
  for (std::size_t t = 0; t < tri_.size(); ++t)
    avg_tri_[t] = sum_tri_[t] / sum_time_;
  for (std::size_t v = 0; v < vert_.size(); ++v)
    avg_vert_[v] = sum_vert_[v] / sum_time_;
  avg_end_ = now_;
}

void WallLoads::sum_averages(const DomainDecomposition& d)
{
  d.sum({avg_tri_.data()->data(), 3 * avg_tri_.size()});
  d.sum({avg_vert_.data()->data(), 3 * avg_vert_.size()});
}

void WallLoads::reset_average()
{
  std::fill(sum_tri_.begin(), sum_tri_.end(), Vec3::Zero());
  std::fill(sum_vert_.begin(), sum_vert_.end(), Vec3::Zero());
  sum_time_ = 0.0;
}

} // namespace beltsim::dem
