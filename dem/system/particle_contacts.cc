#include "dem/system/particle_contacts.h"

#include "dem/contact/contact_force.h"
#include "dem/contact/visit_contact_model.h"
#include "dem/core/parallel.h"
#include "dem/core/plain_vec3.h"

#include <algorithm>
#include <omp.h>
#include <stdexcept>
#include <type_traits>

namespace beltsim::dem {

namespace {

// Touching pairs are handled in blocks: gathered into lane arrays, computed in one vectorised loop
// over the lanes (the contact laws are branch-free for this), then scattered.  A short last block
// repeats its last pair in the spare lanes and scatters only the real ones, so every pair goes
// through the same vector code whatever its position.
constexpr int lanes = 16;

// PairCoefficients as one row per field: a struct per lane would keep the lane loop scalar.
struct LaneCoefficients
{
  double youngs_eff[lanes], shear_eff[lanes], kn[lanes], kt[lanes], beta[lanes], damping_n[lanes],
      damping_t[lanes], friction[lanes], rolling_friction[lanes], rolling_damping[lanes],
      cohesion[lanes];
  static_assert(sizeof(PairCoefficients) == 11 * sizeof(double),
                "a PairCoefficients field is missing from LaneCoefficients");

  void set(int l, const PairCoefficients& c)
  {
    youngs_eff[l] = c.youngs_eff;
    shear_eff[l] = c.shear_eff;
    kn[l] = c.kn;
    kt[l] = c.kt;
    beta[l] = c.beta;
    damping_n[l] = c.damping_n;
    damping_t[l] = c.damping_t;
    friction[l] = c.friction;
    rolling_friction[l] = c.rolling_friction;
    rolling_damping[l] = c.rolling_damping;
    cohesion[l] = c.cohesion;
  }
  PairCoefficients get(int l) const
  {
    return {youngs_eff[l],
            shear_eff[l],
            kn[l],
            kt[l],
            beta[l],
            damping_n[l],
            damping_t[l],
            friction[l],
            rolling_friction[l],
            rolling_damping[l],
            cohesion[l]};
  }
};

struct PairBlock
{
  std::size_t i[lanes], j[lanes], k[lanes];
  // Vectors as three component rows: a[c * lanes + l].
  double d[3 * lanes];  // x_i - x_j
  double dv[3 * lanes]; // v_i - v_j
  double wi[3 * lanes], wj[3 * lanes];
  double ri[lanes], rj[lanes], mi[lanes], mj[lanes], inertia_i[lanes], inertia_j[lanes];
  LaneCoefficients c;
  double ht[3 * lanes], hr[3 * lanes]; // tangential and rolling history, in and out
  double f[3 * lanes], ti[3 * lanes], tj[3 * lanes];
  double power[lanes]; // F . v_rel + M_r . omega_rel: the power the pair gives its particles
};

// The lane loop works on PlainVec3 (Eigen's types would keep it scalar); the particle store on
// Vec3.
inline PlainVec3 lane_vec(const double* a, int l)
{
  return {a[l], a[lanes + l], a[2 * lanes + l]};
}
inline Vec3 lane_eigen(const double* a, int l)
{
  return {a[l], a[lanes + l], a[2 * lanes + l]};
}
inline void set_lane(double* a, int l, const PlainVec3& v)
{
  a[l] = v.x;
  a[lanes + l] = v.y;
  a[2 * lanes + l] = v.z;
}
inline void set_lane(double* a, int l, const Vec3& v)
{
  a[l] = v.x();
  a[lanes + l] = v.y();
  a[2 * lanes + l] = v.z();
}

// The contact of lane l, seen from particle i.
template <class Model, class Rolling>
[[gnu::always_inline]] inline void pair_contact(const Model& model, const Rolling& rolling,
                                                PairBlock& b, int l, double dt)
{
  const PlainVec3 d = lane_vec(b.d, l), wi = lane_vec(b.wi, l), wj = lane_vec(b.wj, l);
  const double ri = b.ri[l], rj = b.rj[l], mi = b.mi[l], mj = b.mj[l];
  const double rsum = ri + rj, dist2 = d.squaredNorm(), dist = std::sqrt(dist2);
  const PlainVec3 n = d * (1.0 / dist);
  const double overlap = rsum - dist;
  const double lever_i = ri - 0.5 * overlap, lever_j = rj - 0.5 * overlap;
  const PairCoefficients c = b.c.get(l);
  BasicContactKinematics<PlainVec3> kin;
  kin.n = n;
  kin.overlap = overlap;
  kin.r_eff = ri * rj / rsum;
  kin.m_eff = mi * mj / (mi + mj);
  kin.v_rel = lane_vec(b.dv, l) - (lever_i * wi + lever_j * wj).cross(n);
  if constexpr (!std::is_same_v<Rolling, NoRollingResistance>) {
    kin.omega_rel = wi - wj;
    // Ai et al. (2011): I_r^-1 = (I_i + m_i r_i^2)^-1 + (I_j + m_j r_j^2)^-1.
    const double ii = b.inertia_i[l] + mi * ri * ri, ij = b.inertia_j[l] + mj * rj * rj;
    kin.inertia_eff = ii * ij / (ii + ij);
  }
  // Radius of the intersection circle of two spheres (SJKR cohesion only).
  const double q = dist2 - rj * rj + ri * ri;
  kin.contact_radius2 = c.cohesion != 0.0 ? std::max(0.0, ri * ri - q * q / (4.0 * dist2)) : 0.0;
  PlainVec3 ht = lane_vec(b.ht, l), hr = lane_vec(b.hr, l);
  const ContactResult<PlainVec3> r = contact_force(model, rolling, c, kin, ht, hr, dt);
  const PlainVec3 nxt = n.cross(r.tangential);
  set_lane(b.ht, l, ht);
  set_lane(b.hr, l, hr);
  set_lane(b.f, l, r.force);
  b.power[l] = r.force.dot(kin.v_rel) + r.rolling_torque.dot(wi - wj);
  set_lane(b.ti, l, r.rolling_torque - lever_i * nxt);
  set_lane(b.tj, l, -r.rolling_torque - lever_j * nxt);
}

// The vectorised loop: one contact per lane.
template <class Model, class Rolling>
void compute_block(const Model& model, const Rolling& rolling, PairBlock& b, double dt)
{
#pragma omp simd
  for (int l = 0; l < lanes; ++l)
    pair_contact(model, rolling, b, l, dt);
}

// Completes the lanes whose pair (i, j, k) and separation d the scan has set.
void gather(PairBlock& b, const ContactLaw& law, const ParticleStore& p, VerletList& list)
{
  for (int l = 0; l < lanes; ++l) {
    const std::size_t i = b.i[l], j = b.j[l], k = b.k[l];
    set_lane(b.dv, l, p.v[i] - p.v[j]);
    set_lane(b.wi, l, p.omega[i]);
    set_lane(b.wj, l, p.omega[j]);
    b.ri[l] = p.radius[i];
    b.rj[l] = p.radius[j];
    b.mi[l] = p.mass[i];
    b.mj[l] = p.mass[j];
    b.inertia_i[l] = p.inertia[i];
    b.inertia_j[l] = p.inertia[j];
    b.c.set(l, law.coefficients(p.material[i], p.material[j]));
    set_lane(b.ht, l, list.tangential(k));
    set_lane(b.hr, l, list.rolling(k));
  }
}

// Returns the power the block's pairs give their particles.
double scatter(const PairBlock& b, int count, int t, ParticleStore& p, VerletList& list,
               ParticleContactWorkspace& work)
{
  ForceBuffers& buffers = work.buffers;
  double power = 0.0;
  for (int l = 0; l < count; ++l) {
    const std::size_t i = b.i[l], j = b.j[l];
    const Vec3 f = lane_eigen(b.f, l);
    power += b.power[l];
    if (work.keep_pair_forces)
      work.pair_force[b.k[l]] = f;
    p.force[i] += f;
    buffers.force(t, j, p) -= f;
    p.torque[i] += lane_eigen(b.ti, l);
    buffers.torque(t, j, p) += lane_eigen(b.tj, l);
    list.tangential(b.k[l]) = lane_eigen(b.ht, l);
    list.rolling(b.k[l]) = lane_eigen(b.hr, l);
  }
  return power;
}

// Thread t's rows in one pass: marks which listed pairs touch, forgets the history of pairs that
// separated, and fills blocks with the touching ones, computing and scattering each block as it
// fills.
template <class Model, class Rolling>
PairContactTotals thread_contacts(const Model& model, const Rolling& rolling, const ContactLaw& law,
                                  ParticleStore& p, VerletList& list, double dt, int t,
                                  ParticleContactWorkspace& work)
{
  // Local raw pointers: the flags are bytes, which may alias anything, so through the containers
  // every base pointer would be reloaded for each pair.
  const double* x = p.x.data()->data();
  const double* radius = p.radius.data();
  const std::size_t* partner = list.partners();
  unsigned char* flag = list.touching_flags();
  PairBlock b;
  int filled = 0;
  PairContactTotals totals;
  const auto flush = [&](int count) {
    gather(b, law, p, list);
    compute_block(model, rolling, b, dt);
    totals.power += scatter(b, count, t, p, list, work);
    totals.touching += static_cast<std::size_t>(count);
  };
  for (std::size_t i = work.buffers.begin(t); i < work.buffers.end(t); ++i) {
    const double xi = x[3 * i], yi = x[3 * i + 1], zi = x[3 * i + 2], ri = radius[i];
    const std::size_t k_end = list.row_end(i);
    for (std::size_t k = list.row_begin(i); k < k_end; ++k) {
      const std::size_t j = partner[k];
      const double dx = xi - x[3 * j], dy = yi - x[3 * j + 1], dz = zi - x[3 * j + 2];
      const double rsum = ri + radius[j];
      // About half the listed pairs touch, so a branch on it would mispredict often: every pair
      // is written to the next free lane, which is taken only by a touching one.  A contact that
      // ended is rare.
      const bool touches = dx * dx + dy * dy + dz * dz < rsum * rsum;
      const bool ended = flag[k] > static_cast<unsigned char>(touches);
      flag[k] = touches;
      b.i[filled] = i;
      b.j[filled] = j;
      b.k[filled] = k;
      b.d[filled] = dx;
      b.d[lanes + filled] = dy;
      b.d[2 * lanes + filled] = dz;
      filled += touches;
      if (ended) [[unlikely]]
        list.clear(k);
      if (filled == lanes) {
        flush(lanes);
        filled = 0;
      }
    }
  }
  if (filled > 0) {
    // A short last block repeats its last pair in the spare lanes.
    for (int l = filled; l < lanes; ++l) {
      b.i[l] = b.i[filled - 1];
      b.j[l] = b.j[filled - 1];
      b.k[l] = b.k[filled - 1];
      for (int c = 0; c < 3; ++c)
        b.d[c * lanes + l] = b.d[c * lanes + filled - 1];
    }
    flush(filled);
  }
  return totals;
}

template <class Model, class Rolling>
PairContactTotals contact_loop(const Model& model, const Rolling& rolling, const ContactLaw& law,
                               ParticleStore& p, VerletList& list, double dt,
                               ParticleContactWorkspace& work)
{
  const std::size_t rows = list.n_rows();
  if (rows != p.n_owned())
    throw std::logic_error("compute_particle_contacts: the Verlet list is out of date");
  const int n_threads = threads_for(rows);
  work.buffers.setup(n_threads, list, p);
  if (work.keep_pair_forces)
    work.pair_force.assign(list.n_pairs(), Vec3::Zero());
  std::size_t touching = 0;
  double power = 0.0;
#pragma omp parallel num_threads(n_threads) reduction(+ : touching, power)
  {
    const int t = omp_get_thread_num();
    work.buffers.start(t, p);
    const PairContactTotals mine = thread_contacts(model, rolling, law, p, list, dt, t, work);
    touching = mine.touching;
    power = mine.power;
#pragma omp barrier
    work.buffers.finish(t, p);
  }
  return {touching, power};
}

} // namespace

PairContactTotals compute_particle_contacts(const ContactLaw& law, ParticleStore& p,
                                            VerletList& list, double dt,
                                            ParticleContactWorkspace& work)
{
  return visit_contact_model(law.model, [&](const auto& model) {
    return visit_rolling_resistance(law.rolling, [&](const auto& rolling) {
      return contact_loop(model, rolling, law, p, list, dt, work);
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
