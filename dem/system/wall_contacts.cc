#include "dem/system/wall_contacts.h"

#include "dem/contact/contact_force.h"
#include "dem/contact/visit_contact_model.h"
#include "dem/core/parallel.h"
#include "dem/walls/mesh_contact.h"

#include <algorithm>
#include <array>
#include <omp.h>
#include <vector>

namespace beltsim::dem {

namespace {

constexpr int max_contacts = ParticleStore::max_wall_contacts;
constexpr std::size_t history_prefetch_distance = 8; // particles

// The history of the last step that a new contact continues, or nullptr.
WallContactHistory* matching_history(std::array<WallContactHistory, max_contacts>& old,
                                     std::array<bool, max_contacts>& taken, int n_old, int wall,
                                     int triangle, const Vec3& normal)
{
  for (int s = 0; s < n_old; ++s)
    if (!taken[s] && old[s].wall == wall && old[s].triangle == triangle)
      return taken[s] = true, &old[s];
  for (int s = 0; s < n_old; ++s)
    if (!taken[s] && old[s].wall == wall && old[s].normal.dot(normal) > 0.99)
      return taken[s] = true, &old[s];
  return nullptr;
}

// Expected cost of near particle k, in units of one without contact.  A particle in contact with
// walls costs far more than one only near them, and in cell order such particles cluster (the
// floor's layer comes first), so equal counts would leave one thread waiting.
double wall_cost(const ParticleStore& p, const std::vector<std::size_t>& near, std::size_t k)
{
  constexpr double contact_cost = 8.0;
  return 1.0 + contact_cost * p.wall_contact_count[near[k]];
}

// Where a contact sits on the unmoved wall and the compressive force it puts on the wall surface.
void set_surface_load(const WallSet& walls, WallContactRecord& r)
{
  if (!walls.is_mesh(r.wall)) {
    r.reference_point = r.point;
    r.normal_force = r.force.dot(r.normal);
    return;
  }
  const TriangleMesh& mesh = walls.mesh(r.wall);
  Vec3 n = mesh.normal(r.triangle);
  if (n.dot(r.normal) < 0.0)
    n = -n;
  r.reference_point = mesh.reference_point(r.triangle, r.bary);
  r.normal_force = r.force.dot(n);
}

template <class Model, class Rolling>
WallContactCount wall_loop(const Model& model, const Rolling& rolling, const ContactLaw& law,
                           const WallSet& walls, ParticleStore& p, double dt,
                           WallContactList& contacts, AdaptivePartition& partition)
{
  const std::vector<std::size_t>& near = walls.near_particles();
  const std::size_t n = near.size();
  const int n_threads = threads_for(n);
  // Each particle's result is independent of the partition, which can follow the timings.
  const std::vector<std::size_t>& cuts =
      partition.cut(n, n_threads, [&](std::size_t k) { return wall_cost(p, near, k); });
  contacts.set_blocks(n_threads);
  std::size_t dropped = 0;
#pragma omp parallel num_threads(n_threads) reduction(+ : dropped)
  {
    const int t = omp_get_thread_num();
    const double start = omp_get_wtime();
    std::vector<WallContactRecord>& out = contacts.block(t);
    out.clear();
    std::array<WallContactRecord, max_contacts> rec;
    std::array<Vec3, max_contacts> wall_velocity;
    for (std::size_t k = cuts[t]; k < cuts[t + 1]; ++k) {
      // The history slots of the near particles are far apart in memory: fetch them ahead.
      if (k + history_prefetch_distance < n) {
        const std::size_t ahead = near[k + history_prefetch_distance];
        const WallContactHistory* h = &p.wall_contacts[ahead * max_contacts];
        __builtin_prefetch(h);
        __builtin_prefetch(h + std::max(p.wall_contact_count[ahead], 1) - 1);
      }
      const std::size_t i = near[k];
      int count = 0;
      const Vec3 c = p.x[i];
      const double r = p.radius[i];

      // Collect this step's contacts: planes first, then meshes, in wall order.
      bool full = false; // more contacts than slots: the extra ones are counted, not kept
      for (std::size_t k = 0; k < walls.planes().size(); ++k) {
        const PlaneWall& w = walls.planes()[k];
        const double dist = w.distance(c);
        if (dist >= r)
          continue;
        if (count == max_contacts) {
          full = true;
          break;
        }
        WallContactRecord& e = rec[count];
        e.wall = walls.plane_ids()[k];
        e.triangle = -1;
        e.bary.setZero();
        e.point = c - dist * w.normal;
        e.normal = w.normal;
        e.overlap = r - dist;
        wall_velocity[count++] = w.tangential_surface_velocity();
      }
      for (std::size_t m = 0; m < walls.meshes().size() && !full; ++m) {
        const TriangleMesh& mesh = walls.meshes()[m];
        const MeshCandidates& cand = walls.candidates(m);
        // One slot more than is free tells whether any contact is left out.
        std::array<MeshContact, max_contacts + 1> found;
        const int free = max_contacts - count;
        int nf =
            find_mesh_contacts(mesh, cand.row(i), cand.row_size(i), c, r, found.data(), free + 1);
        if (nf > free) {
          full = true;
          nf = free;
        }
        for (int f = 0; f < nf; ++f) {
          WallContactRecord& e = rec[count];
          e.wall = walls.mesh_ids()[m];
          e.triangle = found[f].triangle;
          e.bary = found[f].bary;
          e.point = found[f].point;
          e.normal = found[f].normal;
          e.overlap = found[f].overlap;
          wall_velocity[count++] = mesh.velocity_at(found[f].triangle, found[f].bary);
        }
      }
      dropped += full ? 1 : 0;

      const int n_old = p.wall_contact_count[i];
      if (count == 0 && n_old == 0)
        continue; // the common case in a bulk: no wall near
      std::array<WallContactHistory, max_contacts> old;
      std::array<bool, max_contacts> taken{};
      for (int s = 0; s < n_old; ++s)
        old[s] = p.wall_contacts[i * max_contacts + s];
      for (int s = 0; s < count; ++s) {
        WallContactRecord& w = rec[s];
        WallContactHistory h;
        if (const WallContactHistory* prev =
                matching_history(old, taken, n_old, w.wall, w.triangle, w.normal))
          h = *prev;
        h.wall = w.wall;
        h.triangle = w.triangle;
        h.normal = w.normal;
        // The wall is a sphere of infinite radius and mass: R* = R, m* = m.
        const double lever = r - w.overlap;
        ContactKinematics kin;
        kin.n = w.normal;
        kin.overlap = w.overlap;
        kin.r_eff = r;
        kin.m_eff = p.mass[i];
        kin.v_rel = p.v[i] - lever * p.omega[i].cross(w.normal) - wall_velocity[s];
        kin.omega_rel = p.omega[i];
        kin.inertia_eff = p.inertia[i] + p.mass[i] * r * r;
        kin.contact_radius2 = r * r - lever * lever; // cheap enough to set always
        const ContactResult<Vec3> res =
            contact_force(model, rolling, law.coefficients(p.material[i], walls.material(w.wall)),
                          kin, h.tangential, h.rolling, dt);
        w.particle = i;
        w.force = res.force;
        w.wall_velocity = wall_velocity[s];
        w.power = res.force.dot(kin.v_rel) + res.rolling_torque.dot(kin.omega_rel);
        set_surface_load(walls, w);
        out.push_back(w);
        p.force[i] += res.force;
        p.torque[i] += res.rolling_torque - lever * w.normal.cross(res.tangential);
        p.wall_contacts[i * max_contacts + s] = h;
      }
      p.wall_contact_count[i] = count;
    }
    partition.record(t, omp_get_wtime() - start);
  }
  return {contacts.size(), dropped};
}

} // namespace

WallContactCount apply_wall_contacts(const ContactLaw& law, const WallSet& walls, ParticleStore& p,
                                     double dt, WallContactList& contacts,
                                     AdaptivePartition& partition)
{
  return visit_contact_model(law.model, [&](const auto& model) {
    return visit_rolling_resistance(law.rolling, [&](const auto& rolling) {
      return wall_loop(model, rolling, law, walls, p, dt, contacts, partition);
    });
  });
}

} // namespace beltsim::dem
