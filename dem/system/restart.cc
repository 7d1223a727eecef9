#include "dem/system/restart.h"

#include "dem/core/binary_archive.h"

#include <cstdint>
#include <istream>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace beltsim::dem {

namespace {

const char magic[] = "beltsim-dem-restart-3";

// Pair histories field by field: the struct's padding bytes are indeterminate, and identical
// states must give identical files.
void put_pairs(OutputArchive& out, const std::vector<VerletList::Entry>& pairs)
{
  out.put<std::uint64_t>(pairs.size());
  for (const VerletList::Entry& e : pairs) {
    out.put(e.a);
    out.put(e.b);
    out.put(e.h.tangential);
    out.put(e.h.rolling);
    out.put<std::uint8_t>(e.h.touching ? 1 : 0);
  }
}

std::vector<VerletList::Entry> get_pairs(InputArchive& in)
{
  std::vector<VerletList::Entry> pairs(in.get<std::uint64_t>());
  for (VerletList::Entry& e : pairs) {
    e.a = in.get<std::int64_t>();
    e.b = in.get<std::int64_t>();
    e.h.tangential = in.get<Vec3>();
    e.h.rolling = in.get<Vec3>();
    e.h.touching = in.get<std::uint8_t>() != 0;
  }
  return pairs;
}

void write_meshes(OutputArchive& out, WallSet& walls)
{
  out.put<std::uint64_t>(walls.meshes().size());
  for (std::size_t k = 0; k < walls.meshes().size(); ++k) {
    const TriangleMesh& m = walls.meshes()[k];
    std::vector<Vec3> x(m.n_vertices()), v(m.n_vertices());
    for (std::size_t i = 0; i < m.n_vertices(); ++i) {
      x[i] = m.vertex(i);
      v[i] = m.vertex_velocity(i);
    }
    out.put_vector(x);
    out.put_vector(v);
    const MeshMotion* motion = walls.motion(walls.mesh_ids()[k]);
    out.put<std::uint8_t>(motion ? 1 : 0);
    if (motion)
      out.put_block([&](OutputArchive& a) { motion->write_state(a); });
  }
}

void read_meshes(InputArchive& in, WallSet& walls)
{
  if (in.get<std::uint64_t>() != walls.meshes().size())
    throw std::runtime_error("restart file has a different number of meshes than the scene");
  for (std::size_t k = 0; k < walls.meshes().size(); ++k) {
    TriangleMesh& m = walls.meshes()[k];
    std::vector<Vec3> x, v;
    in.get_vector(x, m.n_vertices(), "mesh vertices");
    in.get_vector(v, m.n_vertices(), "mesh vertices");
    m.set_vertex_state(x, v);
    MeshMotion* motion = walls.motion(walls.mesh_ids()[k]);
    const bool stored = in.get<std::uint8_t>() != 0;
    if (stored != (motion != nullptr))
      throw std::runtime_error("restart file: mesh " + std::to_string(walls.mesh_ids()[k]) +
                               (stored ? " moved in the file but has no motion in the scene"
                                       : " has a motion in the scene but not in the file"));
    if (!stored)
      continue;
    std::istringstream block(in.get_string(), std::ios::binary);
    InputArchive a(block);
    motion->read_state(a);
  }
}

void write_sensors(OutputArchive& out, const DemSystem& dem)
{
  out.put<std::uint64_t>(dem.sensors().size());
  for (const auto& s : dem.sensors()) {
    out.put_string(s->name());
    out.put_block([&](OutputArchive& a) { s->write_state(a); });
  }
}

void read_sensors(InputArchive& in, DemSystem& dem)
{
  // By name: names are unique within a scene (Sensor::name), and a continuation may add or
  // leave out sensors.
  std::map<std::string, std::string> stored;
  for (auto n = in.get<std::uint64_t>(); n > 0; --n) {
    std::string name = in.get_string();
    stored[name] = in.get_string();
  }
  for (const auto& s : dem.sensors())
    if (const auto it = stored.find(s->name()); it != stored.end()) {
      std::istringstream block(it->second, std::ios::binary);
      InputArchive a(block);
      s->read_state(a);
    }
}

// A rank holds only its slab's particles and sums: one rank's file would restart wrong.
void require_serial(const DemSystem& dem)
{
  if (dem.distributed())
    throw std::runtime_error("restart files are for serial runs only, not for " +
                             std::to_string(dem.decomposition()->ranks()) + " MPI ranks");
}

} // namespace

void write_restart(DemSystem& dem, std::ostream& stream)
{
  require_serial(dem);
  OutputArchive out(stream);
  out.put_tag(magic);
  out.put(dem.time());
  out.put<std::int64_t>(dem.step_count());
  out.put<std::int64_t>(dem.steps_since_sort());
  out.put<std::uint64_t>(dem.removed_particles());
  out.put<std::int64_t>(dem.next_id());
  const ParticleStore& p = dem.particles();
  const std::size_t n = p.n_owned();
  out.put<std::uint64_t>(n);
  out.put_vector(p.id, n); // owned only: ghosts are rebuilt
  out.put_vector(p.x, n);
  out.put_vector(p.v, n);
  out.put_vector(p.omega, n);
  out.put_vector(p.force, n);
  out.put_vector(p.torque, n);
  out.put_vector(p.radius, n);
  out.put_vector(p.mass, n);
  out.put_vector(p.inertia, n);
  out.put_vector(p.material, n);
  out.put_vector(p.wall_contact_count);
  out.put_vector(p.wall_contacts);
  put_pairs(out, dem.neighbour_list().touching_entries(p));
  write_meshes(out, dem.walls());
  write_sensors(out, dem);
  if (!out.good())
    throw std::runtime_error("writing the restart file failed");
  dem.request_rebuild();
}

void read_restart(DemSystem& dem, std::istream& stream)
{
  require_serial(dem);
  InputArchive in(stream);
  try {
    in.expect_tag(magic);
  } catch (const std::runtime_error&) {
    throw std::runtime_error("not a beltsim DEM restart file (or one of an older version)");
  }
  const double time = in.get<double>();
  const auto steps = in.get<std::int64_t>();
  const auto since_sort = in.get<std::int64_t>();
  const auto removed = in.get<std::uint64_t>();
  const auto next_id = in.get<std::int64_t>();
  const auto n = in.get<std::uint64_t>();
  ParticleStore& p = dem.particles();
  p.resize(n);
  in.get_vector(p.id, n, "particles");
  in.get_vector(p.x, n, "particles");
  in.get_vector(p.v, n, "particles");
  in.get_vector(p.omega, n, "particles");
  in.get_vector(p.force, n, "particles");
  in.get_vector(p.torque, n, "particles");
  in.get_vector(p.radius, n, "particles");
  in.get_vector(p.mass, n, "particles");
  in.get_vector(p.inertia, n, "particles");
  in.get_vector(p.material, n, "particles");
  in.get_vector(p.wall_contact_count, n, "particles");
  in.get_vector(p.wall_contacts, n * ParticleStore::max_wall_contacts, "wall contacts");
  dem.neighbour_list().set_pending_history(get_pairs(in));
  read_meshes(in, dem.walls());
  read_sensors(in, dem);
  dem.restore_clock(time, steps, since_sort, removed, next_id);
}

} // namespace beltsim::dem
