#include "dem/system/particle_contacts.h"

#include "dem/contact/contact_force.h"
#include "dem/contact/visit_contact_model.h"
#include "dem/core/parallel.h"

#include <omp.h>
#include <stdexcept>
#include <type_traits>

namespace beltsim::dem {

namespace {

template <class Model, class Rolling>
std::size_t contact_loop(const Model& model, const Rolling& rolling, const ContactLaw& law,
                         ParticleStore& p, VerletList& list, double dt, ForceBuffers& buffers)
{
  const std::size_t rows = list.n_rows();
  if (rows != p.n_owned())
    throw std::logic_error("compute_particle_contacts: the Verlet list is out of date");
  const int n_threads = threads_for(rows);
  buffers.setup(n_threads, list, p);
  std::size_t touching = 0;
#pragma omp parallel num_threads(n_threads) reduction(+ : touching)
  {
    const int t = omp_get_thread_num();
    buffers.start(t, p);
    for (std::size_t i = buffers.begin(t); i < buffers.end(t); ++i) {
      const Vec3 xi = p.x[i];
      const double ri = p.radius[i];
      for (std::size_t k = list.row_begin(i); k < list.row_end(i); ++k) {
        const std::size_t j = list.partner(k);
        const Vec3 d = xi - p.x[j];
        const double rsum = ri + p.radius[j];
        const double dist2 = d.squaredNorm();
        if (dist2 >= rsum * rsum) {
          if (list.touching(k))
            list.clear(k);
          continue;
        }
        list.set_touching(k, true);
        ++touching;
        const double rj = p.radius[j], mi = p.mass[i], mj = p.mass[j];
        const double dist = std::sqrt(dist2);
        const Vec3 n = d * (1.0 / dist);
        const double overlap = rsum - dist;
        const double lever_i = ri - 0.5 * overlap, lever_j = rj - 0.5 * overlap;
        const PairCoefficients& c = law.coefficients(p.material[i], p.material[j]);
        ContactKinematics kin;
        kin.n = n;
        kin.overlap = overlap;
        kin.r_eff = ri * rj / rsum;
        kin.m_eff = mi * mj / (mi + mj);
        kin.v_rel = p.v[i] - p.v[j] - (lever_i * p.omega[i] + lever_j * p.omega[j]).cross(n);
        if constexpr (!std::is_same_v<Rolling, NoRollingResistance>) {
          kin.omega_rel = p.omega[i] - p.omega[j];
          // Ai et al. (2011): I_r^-1 = (I_i + m_i r_i^2)^-1 + (I_j + m_j r_j^2)^-1.
          const double ii = p.inertia[i] + mi * ri * ri, ij = p.inertia[j] + mj * rj * rj;
          kin.inertia_eff = ii * ij / (ii + ij);
        }
        if (c.cohesion != 0.0) {
          // Radius of the intersection circle of two spheres.
          const double q = dist2 - rj * rj + ri * ri;
          kin.contact_radius2 = std::max(0.0, ri * ri - q * q / (4.0 * dist2));
        }
        const ContactResult r =
            contact_force(model, rolling, c, kin, list.tangential(k), list.rolling(k), dt);
        const Vec3 nxt = n.cross(r.tangential);
        p.force[i] += r.force;
        buffers.force(t, j, p) -= r.force;
        p.torque[i] += r.rolling_torque - lever_i * nxt;
        buffers.torque(t, j, p) -= r.rolling_torque + lever_j * nxt;
      }
    }
#pragma omp barrier
    buffers.finish(t, p);
  }
  return touching;
}

} // namespace

std::size_t compute_particle_contacts(const ContactLaw& law, ParticleStore& p, VerletList& list,
                                      double dt, ForceBuffers& buffers)
{
  return visit_contact_model(law.model, [&](const auto& model) {
    return visit_rolling_resistance(law.rolling, [&](const auto& rolling) {
      return contact_loop(model, rolling, law, p, list, dt, buffers);
    });
  });
}

double particle_contact_energy(const ContactLaw& law, const ParticleStore& p,
                               const VerletList& list)
{
  double energy = 0.0;
  for (std::size_t i = 0; i < list.n_rows(); ++i)
    for (std::size_t k = list.row_begin(i); k < list.row_end(i); ++k) {
      const std::size_t j = list.partner(k);
      const double rsum = p.radius[i] + p.radius[j];
      const double overlap = rsum - (p.x[i] - p.x[j]).norm();
      if (overlap > 0.0)
        energy += law.model.elastic_energy(law.coefficients(p.material[i], p.material[j]), overlap,
                                           p.radius[i] * p.radius[j] / rsum);
    }
  return energy;
}

} // namespace beltsim::dem
