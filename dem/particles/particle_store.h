#pragma once

#include "dem/core/vec3.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace beltsim::dem {

// History of one particle-wall contact: the wall, the triangle (-1 for a plane), the contact
// normal of the last step, the tangential spring and the rolling torque.
struct WallContactHistory
{
  int wall = -1;
  int triangle = -1;
  Vec3 normal = Vec3::Zero();
  Vec3 tangential = Vec3::Zero();
  Vec3 rolling = Vec3::Zero();
};

// Structure of arrays for spheres.  Owned particles occupy [0, n_owned()), ghost copies follow
// them: first the local ones (periodic images of owned particles), then the remote ones (other
// ranks' particles under MPI domain decomposition).  A ghost carries the global id of its owner,
// so contact history keyed by ids survives a particle moving between owned and ghost roles.
class ParticleStore
{
public:
  static constexpr int max_wall_contacts = 4;

  std::size_t n_owned() const { return n_owned_; }
  std::size_t size() const { return x.size(); }
  std::size_t n_ghosts() const { return size() - n_owned_; }

  // Appends an owned particle at rest; returns its local index.  Ghosts must be cleared first.
  std::size_t add(std::int64_t global_id, const Vec3& position, double radius, double density,
                  int material);

  // Sets the number of owned particles (no ghosts), keeping the first ones; the fields of new
  // ones are unset (restart reading fills them all).
  void resize(std::size_t n_owned);
  // Removes all ghosts.
  void clear_ghosts();
  // Appends a ghost copy of owned particle `owner`, displaced by `shift`.
  void add_ghost(std::size_t owner, const Vec3& shift);
  // Appends a ghost of a particle owned by another rank (dem/mpi/halo_exchange.h), whose state
  // the halo exchange refreshes; remote ghosts come after all local ones.
  void add_remote_ghost(std::int64_t global_id, const Vec3& position, const Vec3& velocity,
                        const Vec3& spin, double radius, double mass, double inertia, int material);
  // Copies position (plus shift), velocity and spin from the owners into the local ghosts.
  void update_ghosts();
  // Adds local ghost forces and torques to their owners (the reverse communication of a halo).
  void fold_ghost_forces();

  // Reorders the owned particles: new index k holds old particle order[k].  No ghosts allowed.
  void permute(const std::vector<std::size_t>& order);
  // Keeps the owned particles whose flag is true.  No ghosts allowed.
  void keep(const std::vector<char>& flag);

  // Local index of a local ghost's owner.
  std::size_t ghost_owner(std::size_t ghost) const { return ghost_owner_[ghost - n_owned_]; }
  // Index of the first remote ghost (size() if there is none).
  std::size_t remote_begin() const { return n_owned_ + ghost_owner_.size(); }

  // Named per-particle fields.
  std::vector<std::int64_t> id;
  std::vector<Vec3> x;
  std::vector<Vec3> v;
  std::vector<Vec3> omega;
  std::vector<Vec3> force;
  std::vector<Vec3> torque;
  std::vector<double> radius;
  std::vector<double> mass;
  std::vector<double> inertia;
  std::vector<int> material;
  // Wall contacts of owned particles: wall_contact_count[i] slots from i * max_wall_contacts.
  std::vector<int> wall_contact_count;
  std::vector<WallContactHistory> wall_contacts;

private:
  std::size_t n_owned_ = 0;
  std::vector<std::size_t> ghost_owner_;
  std::vector<Vec3> ghost_shift_;
};

} // namespace beltsim::dem
