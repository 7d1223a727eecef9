#include "output/dem_snapshots.h"

#include <cstdio>

namespace beltsim::output {

namespace {

void append(std::vector<double>& out, const dem::Vec3& v)
{
  out.insert(out.end(), {v.x(), v.y(), v.z()});
}

} // namespace

VtuGrid particle_grid(const dem::ParticleStore& p)
{
  const std::size_t n = p.n_owned();
  VtuGrid g;
  g.cell_type = VtkCell::vertex;
  VtuArray radius{"radius [m]", 1, {}}, velocity{"velocity [m/s]", 3, {}},
      spin{"angular velocity [rad/s]", 3, {}}, force{"force [N]", 3, {}},
      material{"material [-]", 1, {}}, id{"id [-]", 1, {}};
  for (std::size_t i = 0; i < n; ++i) {
    append(g.points, p.x[i]);
    g.connectivity.push_back(static_cast<std::int64_t>(i));
    radius.values.push_back(p.radius[i]);
    append(velocity.values, p.v[i]);
    append(spin.values, p.omega[i]);
    append(force.values, p.force[i]);
    material.values.push_back(p.material[i]);
    id.values.push_back(static_cast<double>(p.id[i]));
  }
  g.point_data = {std::move(radius), std::move(velocity), std::move(spin),
                  std::move(force),  std::move(material), std::move(id)};
  return g;
}

VtuGrid wall_grid(const dem::SensorContext& c)
{
  VtuGrid g;
  g.cell_type = VtkCell::triangle;
  VtuArray wall{"wall [-]", 1, {}}, force{"force [N]", 3, {}}, pressure{"pressure [Pa]", 1, {}},
      velocity{"velocity [m/s]", 3, {}};
  // First triangle of each wall in the merged grid, by wall id.
  std::vector<std::size_t> first(c.walls.size(), 0);
  for (int w = 0; w < c.walls.size(); ++w) {
    if (!c.walls.is_mesh(w))
      continue;
    const dem::TriangleMesh& m = c.walls.mesh(w);
    const auto base = static_cast<std::int64_t>(g.n_points());
    first[w] = wall.values.size();
    for (std::size_t v = 0; v < m.n_vertices(); ++v) {
      append(g.points, m.vertex(v));
      append(velocity.values, m.vertex_velocity(v));
    }
    for (std::size_t t = 0; t < m.n_triangles(); ++t) {
      for (int k : m.triangle(t))
        g.connectivity.push_back(base + k);
      wall.values.push_back(w);
    }
  }
  force.values.assign(3 * wall.values.size(), 0.0);
  pressure.values.assign(wall.values.size(), 0.0);
  c.wall_contacts.for_each([&](const dem::WallContactRecord& r) {
    if (r.triangle < 0)
      return;
    const std::size_t cell = first[r.wall] + static_cast<std::size_t>(r.triangle);
    for (int d = 0; d < 3; ++d)
      force.values[3 * cell + d] -= r.force[d]; // the wall feels the opposite
    pressure.values[cell] += r.normal_force / c.walls.mesh(r.wall).area(r.triangle);
  });
  // Every rank holds every wall, and its own particles' contacts with it.
  c.sum_over_ranks(force.values);
  c.sum_over_ranks(pressure.values);
  g.point_data = {std::move(velocity)};
  g.cell_data = {std::move(wall), std::move(force), std::move(pressure)};
  return g;
}

DemSnapshots::DemSnapshots(std::filesystem::path folder, double interval)
    : folder_(std::move(folder)), interval_(interval), particles_(folder_ / "particles.pvd"),
      walls_(folder_ / "walls.pvd")
{
  std::filesystem::create_directories(folder_ / "snapshots");
}

std::string write_particle_pieces(const std::filesystem::path& folder, const std::string& stem,
                                  const VtuGrid& grid, const dem::DomainDecomposition* ranks)
{
  if (!ranks) {
    write_vtu(folder / (stem + ".vtu"), grid);
    return stem + ".vtu";
  }
  // Rank 0 knows the pieces' names without asking.
  const auto piece = [&](int r) { return stem + "_" + std::to_string(r) + ".vtu"; };
  write_vtu(folder / piece(ranks->rank()), grid);
  std::vector<std::string> pieces;
  for (int r = 0; r < ranks->ranks(); ++r)
    pieces.push_back(piece(r));
  if (ranks->rank() == 0)
    write_pvtu(folder / (stem + ".pvtu"), grid, pieces);
  return stem + ".pvtu";
}

void DemSnapshots::record(const dem::SensorContext& c)
{
  if (c.time < next_ - 0.5 * c.dt)
    return;
  write(c);
  while (next_ < c.time + 0.5 * c.dt)
    next_ += interval_;
}

void DemSnapshots::write(const dem::SensorContext& c)
{
  char index[16];
  std::snprintf(index, sizeof index, "%06zu", taken_++);
  const std::string particles = std::string("particles_") + index,
                    walls = std::string("snapshots/walls_") + index + ".vtu";
  const VtuGrid wall_loads = wall_grid(c); // collective on ranks
  const VtuGrid spheres = particle_grid(c.particles);
  const std::string listed = "snapshots/" + write_particle_pieces(folder_ / "snapshots", particles,
                                                                  spheres, c.decomposition);
  if (c.decomposition && c.decomposition->rank() != 0)
    return;
  write_vtu(folder_ / walls, wall_loads);
  particles_.add(c.time, listed);
  walls_.add(c.time, walls);
}

} // namespace beltsim::output
