#pragma once

#include "dem/core/vec3.h"
#include "dem/system/domain_decomposition.h"
#include "dem/walls/triangle_mesh.h"

#include <vector>

namespace beltsim::dem {

// Forces of the particles on one mesh: per triangle, and distributed to the vertices with the
// barycentric weights of each contact point (what an FE belt needs as nodal loads).  Besides the
// loads of the current step it keeps their time average over windows of fixed length, because
// the FE side wants averaged rather than single-step, noisy loads.
class WallLoads
{
public:
  WallLoads(std::size_t n_triangles, std::size_t n_vertices);

  // Averaging window [s]; 0 (default) averages from the start until reset_average().
  void set_window(double seconds) { window_ = seconds; }

  void begin_step();
  void add(const TriangleMesh& mesh, int triangle, const Vec3& bary, const Vec3& force_on_wall);
  // Adds this step to the running average; publishes it when the window is full.
  void end_step(double time, double dt);

  const std::vector<Vec3>& triangle_forces() const { return tri_; }
  const std::vector<Vec3>& vertex_forces() const { return vert_; }
  // Means over the last completed window (or, with no window, since the last reset).
  const std::vector<Vec3>& averaged_triangle_forces() const { return avg_tri_; }
  const std::vector<Vec3>& averaged_vertex_forces() const { return avg_vert_; }
  double averaged_window_end() const { return avg_end_; }
  void reset_average();
  // Under a domain decomposition: sums the averages just published over the ranks (collective).
  // The single-step loads stay this rank's.
  void sum_averages(const DomainDecomposition& d);

private:
  void publish();

  double window_ = 0.0;
  std::vector<Vec3> tri_, vert_;
  std::vector<Vec3> sum_tri_, sum_vert_;
  double sum_time_ = 0.0;
  std::vector<Vec3> avg_tri_, avg_vert_;
  double avg_end_ = 0.0;
  double now_ = 0.0;
};

} // namespace beltsim::dem
