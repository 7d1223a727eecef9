#include "dem/system/restart.h"

#include "dem/core/binary_archive.h"
#include "dem/core/byte_hash.h"

#include <algorithm>
#include <cstdint>
#include <exception>
#include <istream>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace beltsim::dem {

namespace {

const char magic[] = "beltsim-dem-restart-4";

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

void write_sensors(OutputArchive& out, const std::vector<std::string>& states, const DemSystem& dem)
{
  out.put<std::uint64_t>(dem.sensors().size());
  for (std::size_t k = 0; k < states.size(); ++k) {
    out.put_string(dem.sensors()[k]->name());
    out.put_string(states[k]);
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

// The domain box: a file of another scene's extent (a longer rig, whose particles the slabs of
// this one would take in) fails here, on every rank count.
void put_domain(OutputArchive& out, const DemSettings& s)
{
  out.put(s.domain_lower);
  out.put(s.domain_upper);
  out.put<std::uint8_t>(s.periodic_x ? 1 : 0);
}

void check_domain(InputArchive& in, const DemSettings& s)
{
  const auto lower = in.get<Vec3>(), upper = in.get<Vec3>();
  const bool periodic = in.get<std::uint8_t>() != 0;
  const auto box = [](const Vec3& lo, const Vec3& hi, bool wraps) {
    std::ostringstream text;
    text << "(" << lo.x() << ", " << lo.y() << ", " << lo.z() << ") to (" << hi.x() << ", "
         << hi.y() << ", " << hi.z() << ") m" << (wraps ? ", periodic along x" : "");
    return text.str();
  };
  if (lower != s.domain_lower || upper != s.domain_upper || periodic != s.periodic_x)
    throw std::runtime_error("restart file does not match the scene: its domain is " +
                             box(lower, upper, periodic) + ", the scene's " +
                             box(s.domain_lower, s.domain_upper, s.periodic_x));
}

// A block's bytes: an archive of their own.
template <class F>
std::string bytes_of(F&& write)
{
  std::ostringstream block(std::ios::binary);
  OutputArchive a(block);
  write(a);
  return block.str();
}

// The file holds rank 0's copy of the meshes and sensors, so they must be the same on every
// rank: a sensor that kept a rank's partial sum would restart wrong.  Compared by hashes, whose
// 32-bit halves a maximum over the ranks of each half and of its negative compares exactly.
void require_same_on_every_rank(const DomainDecomposition& d, const std::vector<std::string>& parts,
                                const std::vector<std::string>& names)
{
  std::vector<double> halves;
  for (const std::string& part : parts) {
    const std::uint64_t h = fnv1a(part);
    for (const double half : {static_cast<double>(h >> 32), static_cast<double>(h & 0xffffffffu)})
      halves.insert(halves.end(), {half, -half});
  }
  d.max(halves);
  std::string differ;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const double* max = &halves[4 * k]; // high half, its negative, low half, its negative
    if (max[0] != -max[1] || max[2] != -max[3])
      differ += (differ.empty() ? "" : ", ") + names[k];
  }
  if (!differ.empty())
    throw std::logic_error("restart file: the state of " + differ +
                           " differs between the ranks; a file keeps one copy of it");
}

// A rank's own part: its owned particles with their wall contacts, the pair histories it
// computes (those whose smaller id it owns) and the particles it removed.
std::string own_part(const DemSystem& dem)
{
  return bytes_of([&](OutputArchive& out) {
    const ParticleStore& p = dem.particles();
    const std::size_t n = p.n_owned();
    out.put<std::uint64_t>(dem.removed_particles());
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
    out.put_vector(p.wall_contact_count, n);
    out.put_vector(p.wall_contacts, n * ParticleStore::max_wall_contacts);
    put_pairs(out, dem.neighbours().current_history(p));
  });
}

// `n` values of a field, appended at `first`.
template <class T>
void read_field(InputArchive& in, std::vector<T>& field, std::size_t first, std::size_t n)
{
  std::vector<T> part;
  in.get_vector(part, n, "particles");
  std::copy(part.begin(), part.end(), field.begin() + static_cast<std::ptrdiff_t>(first));
}

struct Particles
{
  std::vector<VerletList::Entry> pairs;
  std::size_t removed = 0;
};

// Appends a rank's part to the owned particles.
void read_part(const std::string& bytes, ParticleStore& p, Particles& read)
{
  std::istringstream stream(bytes, std::ios::binary);
  InputArchive in(stream);
  read.removed += in.get<std::uint64_t>();
  const std::size_t first = p.n_owned(), n = in.get<std::uint64_t>();
  p.resize(first + n);
  read_field(in, p.id, first, n);
  read_field(in, p.x, first, n);
  read_field(in, p.v, first, n);
  read_field(in, p.omega, first, n);
  read_field(in, p.force, first, n);
  read_field(in, p.torque, first, n);
  read_field(in, p.radius, first, n);
  read_field(in, p.mass, first, n);
  read_field(in, p.inertia, first, n);
  read_field(in, p.material, first, n);
  read_field(in, p.wall_contact_count, first, n);
  constexpr std::size_t slots = ParticleStore::max_wall_contacts;
  read_field(in, p.wall_contacts, first * slots, n * slots);
  std::vector<VerletList::Entry> pairs = get_pairs(in);
  read.pairs.insert(read.pairs.end(), pairs.begin(), pairs.end());
}

// Of a file of another rank count, where this rank read every part: it keeps the particles in
// its slab, faces split by their count, and the pair histories whose smaller id it owns (it
// computes those pairs).  Rank 0 counts all removed particles.
void keep_own_slab(DemSystem& dem, DomainDecomposition& d, Particles& read)
{
  ParticleStore& p = dem.particles();
  std::vector<double> x(p.n_owned());
  double r_max = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = p.x[i].x();
    r_max = std::max(r_max, p.radius[i]);
  }
  d.split(x, 2.0 * r_max + dem.settings().skin); // the halo of the next rebuild
  std::vector<char> keep(p.n_owned());
  for (std::size_t i = 0; i < keep.size(); ++i)
    keep[i] = d.owns(p.x[i]);
  p.keep(keep);
  std::vector<std::int64_t> ids(p.id.begin(), p.id.end());
  std::sort(ids.begin(), ids.end());
  std::erase_if(read.pairs, [&](const VerletList::Entry& e) {
    return !std::binary_search(ids.begin(), ids.end(), std::min(e.a, e.b));
  });
  if (d.rank() != 0)
    read.removed = 0;
}

} // namespace

void write_restart(DemSystem& dem, std::ostream& stream)
{
  DomainDecomposition* d = dem.distributed() ? dem.decomposition() : nullptr;
  const std::string meshes = bytes_of([&](OutputArchive& a) { write_meshes(a, dem.walls()); });
  std::vector<std::string> sensors, names{"the meshes"};
  for (const auto& s : dem.sensors()) {
    sensors.push_back(bytes_of([&](OutputArchive& a) { s->write_state(a); }));
    names.push_back("sensor '" + s->name() + "'");
  }
  std::vector<std::string> parts{own_part(dem)};
  if (d) {
    std::vector<std::string> replicated{meshes};
    replicated.insert(replicated.end(), sensors.begin(), sensors.end());
    require_same_on_every_rank(*d, replicated, names);
    parts = d->gather(parts.front());
  }
  dem.request_rebuild();
  if (d && d->rank() != 0)
    return;
  OutputArchive out(stream);
  out.put_tag(magic);
  out.put<std::uint64_t>(parts.size());
  out.put_block([&](OutputArchive& a) {
    if (d)
      d->write_state(a);
  });
  put_domain(out, dem.settings());
  out.put(dem.time());
  out.put<std::int64_t>(dem.step_count());
  out.put<std::int64_t>(dem.steps_since_sort());
  out.put<std::int64_t>(dem.next_id());
  out.put_string(meshes);
  write_sensors(out, sensors, dem);
  for (const std::string& part : parts)
    out.put_string(part);
  if (!out.good())
    throw std::runtime_error("writing the restart file failed");
}

void read_restart(DemSystem& dem, std::istream& stream)
{
  InputArchive in(stream);
  try {
    in.expect_tag(magic);
  } catch (const std::runtime_error&) {
    throw std::runtime_error("not a beltsim DEM restart file (or one of an older version)");
  }
  DomainDecomposition* d = dem.distributed() ? dem.decomposition() : nullptr;
  const int ranks = d ? d->ranks() : 1, rank = d ? d->rank() : 0;
  const auto file_ranks = in.get<std::uint64_t>();
  const std::string faces = in.get_string();
  check_domain(in, dem.settings());
  const double time = in.get<double>();
  const auto steps = in.get<std::int64_t>();
  const auto since_sort = in.get<std::int64_t>();
  const auto next_id = in.get<std::int64_t>();
  {
    std::istringstream block(in.get_string(), std::ios::binary);
    InputArchive a(block);
    read_meshes(a, dem.walls());
  }
  read_sensors(in, dem);
  ParticleStore& p = dem.particles();
  p.resize(0);
  Particles read;
  if (file_ranks == static_cast<std::uint64_t>(ranks)) {
    // As written: each rank its own part, with the faces and the balancer's counters.
    if (d) {
      std::istringstream block(faces, std::ios::binary);
      InputArchive a(block);
      d->read_state(a);
    }
    for (int r = 0; r < ranks; ++r)
      if (r == rank)
        read_part(in.get_string(), p, read);
      else
        in.skip_string();
  } else {
    for (std::uint64_t r = 0; r < file_ranks; ++r)
      read_part(in.get_string(), p, read);
    if (d)
      keep_own_slab(dem, *d, read);
  }
  dem.neighbour_list().set_pending_history(std::move(read.pairs));
  dem.restore_clock(time, steps, since_sort, read.removed, next_id);
}

void agree_on_errors(const DemSystem& dem, const std::function<void()>& f)
{
  std::exception_ptr error;
  try {
    f();
  } catch (const std::exception&) {
    error = std::current_exception();
  }
  if (!dem.distributed()) {
    if (error)
      std::rethrow_exception(error);
    return;
  }
  const DomainDecomposition& d = *dem.decomposition();
  // The lowest rank that failed, as ranks - rank (0: none).
  double failed = error ? d.ranks() - d.rank() : 0.0;
  d.max({&failed, 1});
  if (error)
    std::rethrow_exception(error);
  if (failed > 0.0)
    throw std::runtime_error("rank " + std::to_string(d.ranks() - static_cast<int>(failed)) +
                             " failed (its message says why)");
}

} // namespace beltsim::dem
