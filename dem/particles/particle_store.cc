#include "dem/particles/particle_store.h"

#include <numbers>
#include <stdexcept>

namespace beltsim::dem {

namespace {

template <class T>
void apply_order(std::vector<T>& field, const std::vector<std::size_t>& order)
{
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    out[k] = field[order[k]];
  field.swap(out);
}

} // namespace

std::size_t ParticleStore::add(std::int64_t global_id, const Vec3& position, double r,
                               double density, int material_id)
{
  if (n_ghosts() != 0)
    throw std::logic_error("ParticleStore::add: clear the ghosts first");
  const double m = 4.0 / 3.0 * std::numbers::pi * r * r * r * density;
  id.push_back(global_id);
  x.push_back(position);
  v.push_back(Vec3::Zero());
  omega.push_back(Vec3::Zero());
  force.push_back(Vec3::Zero());
  torque.push_back(Vec3::Zero());
  radius.push_back(r);
  mass.push_back(m);
  inertia.push_back(0.4 * m * r * r); // solid sphere: I = 2/5 m r^2
  material.push_back(material_id);
  wall_contact_count.push_back(0);
  wall_contacts.resize(wall_contacts.size() + max_wall_contacts);
  return n_owned_++;
}

void ParticleStore::resize(std::size_t n)
{
  n_owned_ = n;
  clear_ghosts();
  wall_contact_count.resize(n);
  wall_contacts.resize(n * max_wall_contacts);
}

void ParticleStore::clear_ghosts()
{
  const std::size_t n = n_owned_;
  id.resize(n);
  x.resize(n);
  v.resize(n);
  omega.resize(n);
  force.resize(n);
  torque.resize(n);
  radius.resize(n);
  mass.resize(n);
  inertia.resize(n);
  material.resize(n);
  ghost_owner_.clear();
  ghost_shift_.clear();
}

void ParticleStore::add_ghost(std::size_t owner, const Vec3& shift)
{
  if (remote_begin() != size())
    throw std::logic_error("ParticleStore::add_ghost: local ghosts come before remote ones");
  // Copies, as the fields grow while they are read.
  add_remote_ghost(id[owner], x[owner] + shift, Vec3(v[owner]), Vec3(omega[owner]), radius[owner],
                   mass[owner], inertia[owner], material[owner]);
  ghost_owner_.push_back(owner);
  ghost_shift_.push_back(shift);
}

void ParticleStore::add_remote_ghost(std::int64_t global_id, const Vec3& position,
                                     const Vec3& velocity, const Vec3& spin, double r, double m,
                                     double moment, int material_id)
{
  id.push_back(global_id);
  x.push_back(position);
  v.push_back(velocity);
  omega.push_back(spin);
  force.push_back(Vec3::Zero());
  torque.push_back(Vec3::Zero());
  radius.push_back(r);
  mass.push_back(m);
  inertia.push_back(moment);
  material.push_back(material_id);
}

void ParticleStore::update_ghosts()
{
  for (std::size_t g = 0; g < ghost_owner_.size(); ++g) {
    const std::size_t o = ghost_owner_[g];
    x[n_owned_ + g] = x[o] + ghost_shift_[g];
    v[n_owned_ + g] = v[o];
    omega[n_owned_ + g] = omega[o];
  }
}

void ParticleStore::fold_ghost_forces()
{
  // Serial and in ghost order, so the sums are deterministic.
  for (std::size_t g = 0; g < ghost_owner_.size(); ++g) {
    const std::size_t o = ghost_owner_[g];
    force[o] += force[n_owned_ + g];
    torque[o] += torque[n_owned_ + g];
  }
}

void ParticleStore::permute(const std::vector<std::size_t>& order)
{
  if (n_ghosts() != 0 || order.size() != n_owned_)
    throw std::logic_error("ParticleStore::permute: needs a full order and no ghosts");
  apply_order(id, order);
  apply_order(x, order);
  apply_order(v, order);
  apply_order(omega, order);
  apply_order(force, order);
  apply_order(torque, order);
  apply_order(radius, order);
  apply_order(mass, order);
  apply_order(inertia, order);
  apply_order(material, order);
  apply_order(wall_contact_count, order);
  std::vector<WallContactHistory> walls(wall_contacts.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    for (int s = 0; s < max_wall_contacts; ++s)
      walls[k * max_wall_contacts + s] = wall_contacts[order[k] * max_wall_contacts + s];
  wall_contacts.swap(walls);
}

void ParticleStore::keep(const std::vector<char>& flag)
{
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < n_owned_; ++i)
    if (flag[i])
      order.push_back(i);
  const std::size_t n = order.size();
  // permute() needs an order over all particles: append the removed ones, then cut them off.
  for (std::size_t i = 0; i < n_owned_; ++i)
    if (!flag[i])
      order.push_back(i);
  permute(order);
  resize(n);
}

} // namespace beltsim::dem
