#include "dem/system/restart.h"

#include <cstdint>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>

namespace beltsim::dem {

namespace {

const char magic[] = "beltsim-dem-restart-2";

template <class T>
void put(std::ostream& out, const T& v)
{
  out.write(reinterpret_cast<const char*>(&v), sizeof(T));
}

template <class T>
void put_vector(std::ostream& out, const std::vector<T>& v)
{
  put<std::uint64_t>(out, v.size());
  out.write(reinterpret_cast<const char*>(v.data()),
            static_cast<std::streamsize>(v.size() * sizeof(T)));
}

template <class T>
T get(std::istream& in)
{
  T v;
  if (!in.read(reinterpret_cast<char*>(&v), sizeof(T)))
    throw std::runtime_error("restart file truncated");
  return v;
}

template <class T>
void get_vector(std::istream& in, std::vector<T>& v, std::size_t expected)
{
  if (get<std::uint64_t>(in) != expected)
    throw std::runtime_error("restart file does not match the scene");
  v.resize(expected);
  if (!in.read(reinterpret_cast<char*>(v.data()),
               static_cast<std::streamsize>(expected * sizeof(T))))
    throw std::runtime_error("restart file truncated");
}

// Pair histories field by field: the struct's padding bytes are indeterminate, and identical
// states must give identical files.
void put_pairs(std::ostream& out, const std::vector<VerletList::Entry>& pairs)
{
  put<std::uint64_t>(out, pairs.size());
  for (const VerletList::Entry& e : pairs) {
    put(out, e.a);
    put(out, e.b);
    put(out, e.h.tangential);
    put(out, e.h.rolling);
    put<std::uint8_t>(out, e.h.touching ? 1 : 0);
  }
}

std::vector<VerletList::Entry> get_pairs(std::istream& in)
{
  std::vector<VerletList::Entry> pairs(get<std::uint64_t>(in));
  for (VerletList::Entry& e : pairs) {
    e.a = get<std::int64_t>(in);
    e.b = get<std::int64_t>(in);
    e.h.tangential = get<Vec3>(in);
    e.h.rolling = get<Vec3>(in);
    e.h.touching = get<std::uint8_t>(in) != 0;
  }
  return pairs;
}

// The owned part of a per-particle field (ghosts are rebuilt after reading).
template <class T>
std::vector<T> owned(const std::vector<T>& v, std::size_t n)
{
  return std::vector<T>(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n));
}

} // namespace

void write_restart(DemSystem& dem, std::ostream& out)
{
  out.write(magic, sizeof magic);
  put(out, dem.time());
  put<std::int64_t>(out, dem.step_count());
  put<std::int64_t>(out, dem.steps_since_sort());
  put<std::uint64_t>(out, dem.removed_particles());
  put<std::int64_t>(out, dem.next_id());
  const ParticleStore& p = dem.particles();
  const std::size_t n = p.n_owned();
  put<std::uint64_t>(out, n);
  put_vector(out, owned(p.id, n));
  put_vector(out, owned(p.x, n));
  put_vector(out, owned(p.v, n));
  put_vector(out, owned(p.omega, n));
  put_vector(out, owned(p.force, n));
  put_vector(out, owned(p.torque, n));
  put_vector(out, owned(p.radius, n));
  put_vector(out, owned(p.mass, n));
  put_vector(out, owned(p.inertia, n));
  put_vector(out, owned(p.material, n));
  put_vector(out, p.wall_contact_count);
  put_vector(out, p.wall_contacts);
  put_pairs(out, dem.neighbour_list().touching_entries(p));
  const auto& meshes = dem.walls().meshes();
  put<std::uint64_t>(out, meshes.size());
  for (const TriangleMesh& m : meshes) {
    std::vector<Vec3> x(m.n_vertices()), v(m.n_vertices());
    for (std::size_t k = 0; k < m.n_vertices(); ++k) {
      x[k] = m.vertex(k);
      v[k] = m.vertex_velocity(k);
    }
    put_vector(out, x);
    put_vector(out, v);
  }
  if (!out)
    throw std::runtime_error("writing the restart file failed");
  dem.request_rebuild();
}

void read_restart(DemSystem& dem, std::istream& in)
{
  char head[sizeof magic];
  if (!in.read(head, sizeof magic) || std::string(head) != magic)
    throw std::runtime_error("not a beltsim DEM restart file");
  const double time = get<double>(in);
  const auto steps = get<std::int64_t>(in);
  const auto since_sort = get<std::int64_t>(in);
  const auto removed = get<std::uint64_t>(in);
  const auto next_id = get<std::int64_t>(in);
  const auto n = get<std::uint64_t>(in);
  ParticleStore& p = dem.particles();
  p.resize(n);
  get_vector(in, p.id, n);
  get_vector(in, p.x, n);
  get_vector(in, p.v, n);
  get_vector(in, p.omega, n);
  get_vector(in, p.force, n);
  get_vector(in, p.torque, n);
  get_vector(in, p.radius, n);
  get_vector(in, p.mass, n);
  get_vector(in, p.inertia, n);
  get_vector(in, p.material, n);
  get_vector(in, p.wall_contact_count, n);
  get_vector(in, p.wall_contacts, n * ParticleStore::max_wall_contacts);
  std::vector<VerletList::Entry> pairs = get_pairs(in);
  dem.neighbour_list().set_pending_history(std::move(pairs));
  auto& meshes = dem.walls().meshes();
  if (get<std::uint64_t>(in) != meshes.size())
    throw std::runtime_error("restart file has a different number of meshes");
  for (TriangleMesh& m : meshes) {
    std::vector<Vec3> x, v;
    get_vector(in, x, m.n_vertices());
    get_vector(in, v, m.n_vertices());
    if (!m.has_kinematics())
      m.set_vertex_state(x, v);
  }
  dem.restore_clock(time, steps, since_sort, removed, next_id);
}

} // namespace beltsim::dem
