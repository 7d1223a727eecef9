#include "dem/mpi/particle_migration.h"

#include <algorithm>

namespace beltsim::dem::mpi {

namespace {

// A particle as doubles: id, x, v, omega, force, torque, radius, mass, inertia, material, the
// wall-contact count and every wall slot (wall, triangle, normal, tangential, rolling).  Ids
// and small integers are exact in a double.
constexpr std::size_t wall_slot_doubles = 11;
constexpr std::size_t particle_doubles =
    1 + 5 * 3 + 4 + 1 + ParticleStore::max_wall_contacts * wall_slot_doubles;
// A pair history: both ids, tangential spring, rolling torque (only touching pairs are kept).
constexpr std::size_t entry_doubles = 8;

void put(std::vector<double>& out, const Vec3& v)
{
  out.insert(out.end(), {v.x(), v.y(), v.z()});
}

Vec3 get_vec(const double*& in)
{
  const Vec3 v(in[0], in[1], in[2]);
  in += 3;
  return v;
}

void pack_particle(const ParticleStore& p, std::size_t i, std::vector<double>& out)
{
  out.push_back(static_cast<double>(p.id[i]));
  for (const Vec3* v : {&p.x[i], &p.v[i], &p.omega[i], &p.force[i], &p.torque[i]})
    put(out, *v);
  out.insert(out.end(), {p.radius[i], p.mass[i], p.inertia[i], static_cast<double>(p.material[i]),
                         static_cast<double>(p.wall_contact_count[i])});
  for (int s = 0; s < ParticleStore::max_wall_contacts; ++s) {
    const WallContactHistory& h = p.wall_contacts[i * ParticleStore::max_wall_contacts + s];
    out.insert(out.end(), {static_cast<double>(h.wall), static_cast<double>(h.triangle)});
    for (const Vec3* v : {&h.normal, &h.tangential, &h.rolling})
      put(out, *v);
  }
}

void unpack_particle(const double* in, ParticleStore& p, std::size_t i)
{
  p.id[i] = static_cast<std::int64_t>(*in++);
  for (Vec3* v : {&p.x[i], &p.v[i], &p.omega[i], &p.force[i], &p.torque[i]})
    *v = get_vec(in);
  p.radius[i] = in[0];
  p.mass[i] = in[1];
  p.inertia[i] = in[2];
  p.material[i] = static_cast<int>(in[3]);
  p.wall_contact_count[i] = static_cast<int>(in[4]);
  in += 5;
  for (int s = 0; s < ParticleStore::max_wall_contacts; ++s) {
    WallContactHistory& h = p.wall_contacts[i * ParticleStore::max_wall_contacts + s];
    h.wall = static_cast<int>(in[0]);
    h.triangle = static_cast<int>(in[1]);
    in += 2;
    for (Vec3* v : {&h.normal, &h.tangential, &h.rolling})
      *v = get_vec(in);
  }
}

void pack_entry(const VerletList::Entry& e, std::vector<double>& out)
{
  out.insert(out.end(), {static_cast<double>(e.a), static_cast<double>(e.b)});
  put(out, e.h.tangential);
  put(out, e.h.rolling);
}

VerletList::Entry unpack_entry(const double* in)
{
  VerletList::Entry e{static_cast<std::int64_t>(in[0]), static_cast<std::int64_t>(in[1]), {}};
  in += 2;
  e.h.tangential = get_vec(in);
  e.h.rolling = get_vec(in);
  e.h.touching = true;
  return e;
}

} // namespace

std::size_t ParticleMigration::hop(ParticleStore& p, std::vector<VerletList::Entry>& pair_history,
                                   const Destination& destination, NeighbourExchange& exchange)
{
  // Each buffer: the number of particles, their records, then the pair histories.
  std::array<std::vector<std::int64_t>, 2> leaving;
  std::vector<char> keep(p.n_owned(), 1);
  for (Side s : {lower, upper})
    out_[s].assign(1, 0.0);
  for (std::size_t i = 0; i < p.n_owned(); ++i) {
    const int s = destination(p.x[i]);
    if (s < 0)
      continue;
    keep[i] = 0;
    leaving[s].push_back(p.id[i]);
    pack_particle(p, i, out_[s]);
    out_[s][0] += 1.0;
  }
  const std::size_t sent = leaving[lower].size() + leaving[upper].size();
  for (auto& ids : leaving)
    std::sort(ids.begin(), ids.end());
  std::vector<VerletList::Entry> staying;
  for (const VerletList::Entry& e : pair_history) {
    const std::int64_t smaller = std::min(e.a, e.b);
    int side = -1;
    for (Side s : {lower, upper})
      if (std::binary_search(leaving[s].begin(), leaving[s].end(), smaller))
        side = s;
    if (side < 0)
      staying.push_back(e);
    else
      pack_entry(e, out_[side]);
  }
  pair_history.swap(staying);
  if (sent > 0)
    p.keep(keep);

  exchange.exchange(out_, in_);
  for (Side s : {lower, upper}) {
    if (in_[s].empty())
      continue;
    const std::size_t n = static_cast<std::size_t>(in_[s][0]), first = p.n_owned();
    p.resize(first + n);
    const double* in = in_[s].data() + 1;
    for (std::size_t k = 0; k < n; ++k, in += particle_doubles)
      unpack_particle(in, p, first + k);
    for (const double* end = in_[s].data() + in_[s].size(); in < end; in += entry_doubles)
      pair_history.push_back(unpack_entry(in));
  }
  return sent;
}

} // namespace beltsim::dem::mpi
