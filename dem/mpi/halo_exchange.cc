#include "dem/mpi/halo_exchange.h"

namespace beltsim::dem::mpi {

namespace {

// A new ghost: id, x, v, omega, radius, mass, inertia, material.  A refresh: x, v, omega.  A
// fold: force, torque.
constexpr std::size_t ghost_doubles = 14, motion_doubles = 9, load_doubles = 6;

void put(std::vector<double>& out, const Vec3& v)
{
  out.insert(out.end(), {v.x(), v.y(), v.z()});
}

Vec3 vec_at(const double* in)
{
  return {in[0], in[1], in[2]};
}

} // namespace

void HaloExchange::build(ParticleStore& p, double lower_x, double upper_x, double halo,
                         const std::array<double, 2>& shift, NeighbourExchange& exchange)
{
  shift_ = shift;
  for (Side s : {lower, upper}) {
    send_[s].clear();
    out_[s].clear();
    if (exchange.neighbour(s) == MPI_PROC_NULL)
      continue;
    for (std::size_t i = 0; i < p.n_owned(); ++i) {
      const double x = p.x[i].x();
      if (s == lower ? x < lower_x + halo : x >= upper_x - halo)
        send_[s].push_back(i);
    }
    for (std::size_t i : send_[s]) {
      out_[s].push_back(static_cast<double>(p.id[i]));
      put(out_[s], p.x[i] + Vec3(shift_[s], 0.0, 0.0));
      put(out_[s], p.v[i]);
      put(out_[s], p.omega[i]);
      out_[s].insert(out_[s].end(),
                     {p.radius[i], p.mass[i], p.inertia[i], static_cast<double>(p.material[i])});
    }
  }
  exchange.exchange(out_, in_);
  for (Side s : {lower, upper}) {
    recv_begin_[s] = p.size();
    recv_count_[s] = in_[s].size() / ghost_doubles;
    for (const double* g = in_[s].data(); g < in_[s].data() + in_[s].size(); g += ghost_doubles)
      p.add_remote_ghost(static_cast<std::int64_t>(g[0]), vec_at(g + 1), vec_at(g + 4),
                         vec_at(g + 7), g[10], g[11], g[12], static_cast<int>(g[13]));
  }
}

void HaloExchange::pack_motion(const ParticleStore& p)
{
  for (Side s : {lower, upper}) {
    out_[s].clear();
    for (std::size_t i : send_[s]) {
      put(out_[s], p.x[i] + Vec3(shift_[s], 0.0, 0.0));
      put(out_[s], p.v[i]);
      put(out_[s], p.omega[i]);
    }
    in_[s].resize(recv_count_[s] * motion_doubles);
  }
}

void HaloExchange::update(ParticleStore& p, NeighbourExchange& exchange)
{
  pack_motion(p);
  exchange.exchange(out_, in_, true);
  for (Side s : {lower, upper})
    for (std::size_t k = 0; k < recv_count_[s]; ++k) {
      const double* g = in_[s].data() + k * motion_doubles;
      const std::size_t slot = recv_begin_[s] + k;
      p.x[slot] = vec_at(g);
      p.v[slot] = vec_at(g + 3);
      p.omega[slot] = vec_at(g + 6);
    }
}

void HaloExchange::fold(ParticleStore& p, NeighbourExchange& exchange)
{
  // The forces on the ghosts received from a side go back to that side.
  for (Side s : {lower, upper}) {
    out_[s].clear();
    for (std::size_t k = 0; k < recv_count_[s]; ++k) {
      put(out_[s], p.force[recv_begin_[s] + k]);
      put(out_[s], p.torque[recv_begin_[s] + k]);
    }
    in_[s].resize(send_[s].size() * load_doubles);
  }
  exchange.exchange(out_, in_, true);
  for (Side s : {lower, upper})
    for (std::size_t k = 0; k < send_[s].size(); ++k) {
      const double* g = in_[s].data() + k * load_doubles;
      p.force[send_[s][k]] += vec_at(g);
      p.torque[send_[s][k]] += vec_at(g + 3);
    }
}

} // namespace beltsim::dem::mpi
