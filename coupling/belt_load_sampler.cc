#include "coupling/belt_load_sampler.h"

#include <cmath>
#include <stdexcept>

namespace beltsim::coupling {

BeltLoadSampler::BeltLoadSampler(const BeltWall& wall, const BeltWaveMotion& motion,
                                 int belt_wall_id, const trough::TroughSection& top_face,
                                 const fem::BeltSurface& fe, const WingBins& bins,
                                 const dem::Vec3& gravity)
    : wall_(wall), motion_(motion), wall_id_(belt_wall_id), top_(top_face),
      fe_columns_(fe.n_across), fe_rows_(fe.n_along - 1), gravity_(gravity), bins_(bins),
      n_across_(static_cast<std::size_t>(std::ceil(bins.across_length / bins.across_width - 1e-9)))
{
  for (Sums* sums : {&sums_, &unsummed_}) {
    sums->impulse.assign(fe.n_vertices(), dem::Vec3::Zero());
    for (auto& w : sums->wing)
      w.assign(bins_.along * static_cast<std::size_t>(wall.spans()) * n_across_, 0.0);
  }
}

void BeltLoadSampler::Sums::clear()
{
  std::fill(impulse.begin(), impulse.end(), dem::Vec3::Zero());
  for (auto& w : wing)
    std::fill(w.begin(), w.end(), 0.0);
  belt_work = absorbed_work = gravity_work = 0.0;
  belt_impulse.setZero();
}

std::vector<double> BeltLoadSampler::Sums::flat() const
{
  std::vector<double> out;
  out.reserve(3 * impulse.size() + wing[0].size() + wing[1].size() + 6);
  for (const dem::Vec3& v : impulse)
    out.insert(out.end(), {v.x(), v.y(), v.z()});
  for (const auto& w : wing)
    out.insert(out.end(), w.begin(), w.end());
  out.insert(out.end(), {belt_work, absorbed_work, gravity_work, belt_impulse.x(), belt_impulse.y(),
                         belt_impulse.z()});
  return out;
}

void BeltLoadSampler::Sums::add_flat(const std::vector<double>& values)
{
  auto next = values.begin();
  for (dem::Vec3& v : impulse)
    for (int d = 0; d < 3; ++d)
      v[d] += *next++;
  for (auto& w : wing)
    for (double& x : w)
      x += *next++;
  for (double* x : {&belt_work, &absorbed_work, &gravity_work})
    *x += *next++;
  for (int d = 0; d < 3; ++d)
    belt_impulse[d] += *next++;
}

void BeltLoadSampler::reset()
{
  duration_ = 0.0;
  sums_.clear();
  unsummed_.clear();
}

double BeltLoadSampler::up_wing(const dem::Vec3& p, int& wing) const
{
  const Eigen::Vector2d yz(p.y(), p.z());
  for (trough::Panel side : trough::both_wings) {
    const Eigen::Vector2d j = top_.junction(side);
    if (trough::side_sign(side) * (p.y() - j.x()) > 0.0) {
      wing = trough::wing_index(side);
      return (yz - j).dot(trough::TroughSection::up_wing(side, top_.wing_angle));
    }
  }
  return -1.0;
}

void BeltLoadSampler::record(const dem::SensorContext& c)
{
  duration_ += c.dt;
  // Serial: straight into the window's sums.  On ranks apart, until window() sums the ranks'.
  ranks_ = c.decomposition;
  Sums& sums = ranks_ ? unsummed_ : sums_;
  sums.absorbed_work -= c.contact_power * c.dt;
  // A bed that still compacts (or swells) turns potential energy into dissipation.
  double gravity_power = 0.0;
  for (std::size_t i = 0; i < c.particles.n_owned(); ++i)
    gravity_power += c.particles.mass[i] * gravity_.dot(c.particles.v[i]);
  sums.gravity_work += gravity_power * c.dt;
  const dem::TriangleMesh& mesh = c.walls.mesh(wall_id_);
  const double a = wall_.period(), row = a / static_cast<double>(fe_rows_);
  const double bin_x = a / static_cast<double>(bins_.along);
  const std::size_t box_bins = bins_.along * static_cast<std::size_t>(wall_.spans());
  c.wall_contacts.for_each([&](const dem::WallContactRecord& r) {
    if (r.wall != wall_id_)
      return;
    const dem::Vec3 on_belt = -r.force;
    sums.belt_work += r.force.dot(r.wall_velocity) * c.dt;
    sums.belt_impulse += on_belt * c.dt;
    // To the FE vertices: barycentric across the triangle, linear between the FE rows that
    // enclose each corner's lab-frame position.
    const std::array<int, 3>& tri = mesh.triangle(static_cast<std::size_t>(r.triangle));
    for (int k = 0; k < 3; ++k) {
      const std::size_t v = static_cast<std::size_t>(tri[k]);
      const double f = motion_.lab_x(wall_.material_x(v), c.time) / row;
      const std::size_t i0 = static_cast<std::size_t>(f) % fe_rows_, i1 = (i0 + 1) % fe_rows_;
      const double t = f - std::floor(f), w = r.bary[k] * c.dt;
      const std::size_t j = wall_.column(v);
      sums.impulse[i0 * fe_columns_ + j] += (1.0 - t) * w * on_belt;
      sums.impulse[i1 * fe_columns_ + j] += t * w * on_belt;
    }
    int wing = 0;
    const double s = up_wing(r.reference_point, wing);
    if (s < 0.0 || s >= bins_.across_width * static_cast<double>(n_across_))
      return;
    const double x = motion_.box_x(r.reference_point.x(), c.time);
    const std::size_t ix = std::min(box_bins - 1, static_cast<std::size_t>(x / bin_x));
    const std::size_t is = static_cast<std::size_t>(s / bins_.across_width);
    sums.wing[static_cast<std::size_t>(wing)][ix * n_across_ + is] += r.normal_force * c.dt;
  });
}

BeltLoadWindow BeltLoadSampler::window()
{
  if (ranks_) {
    std::vector<double> booked = unsummed_.flat();
    ranks_->sum(booked);
    sums_.add_flat(booked);
    unsummed_.clear();
  }
  BeltLoadWindow w;
  w.duration = duration_;
  if (duration_ <= 0.0)
    return w;
  const double inv = 1.0 / duration_;
  // The FE solves one span: it takes the mean of the spans.  The twin row (x = a) carries
  // nothing: the FE ties it to the first.
  const double per_span = inv / static_cast<double>(wall_.spans());
  w.loads.forces.assign((fe_rows_ + 1) * fe_columns_, Eigen::Vector3d::Zero());
  for (std::size_t k = 0; k < sums_.impulse.size() && k < fe_rows_ * fe_columns_; ++k)
    w.loads.forces[k] = sums_.impulse[k] * per_span;
  const double bin_area = wall_.period() / static_cast<double>(bins_.along) * bins_.across_width;
  for (int s = 0; s < 2; ++s) {
    w.wing_pressure[s].resize(sums_.wing[s].size());
    for (std::size_t k = 0; k < sums_.wing[s].size(); ++k)
      w.wing_pressure[s][k] = sums_.wing[s][k] * inv / bin_area;
  }
  w.belt_power = sums_.belt_work * inv;
  w.absorbed_power = sums_.absorbed_work * inv;
  w.gravity_power = sums_.gravity_work * inv;
  w.belt_force = sums_.belt_impulse * inv;
  return w;
}

BeltLoadWindow remainder(const BeltLoadWindow& whole, const BeltLoadWindow& part)
{
  BeltLoadWindow r = whole;
  r.duration = whole.duration - part.duration;
  if (!(r.duration > 0.0) || part.loads.forces.size() != whole.loads.forces.size())
    throw std::invalid_argument("remainder: `part` is not an earlier part of `whole`");
  const double a = whole.duration / r.duration, b = part.duration / r.duration;
  for (std::size_t k = 0; k < r.loads.forces.size(); ++k)
    r.loads.forces[k] = a * whole.loads.forces[k] - b * part.loads.forces[k];
  for (int s = 0; s < 2; ++s)
    for (std::size_t k = 0; k < r.wing_pressure[s].size(); ++k)
      r.wing_pressure[s][k] = a * whole.wing_pressure[s][k] - b * part.wing_pressure[s][k];
  r.belt_power = a * whole.belt_power - b * part.belt_power;
  r.absorbed_power = a * whole.absorbed_power - b * part.absorbed_power;
  r.gravity_power = a * whole.gravity_power - b * part.gravity_power;
  r.belt_force = a * whole.belt_force - b * part.belt_force;
  return r;
}

// The window's sums: a restart continues after a completed iteration, whose window was read (and
// so summed over the ranks) whole; the next window starts afresh.
void BeltLoadSampler::write_state(dem::OutputArchive& out) const
{
  out.put(duration_);
  out.put_vector(sums_.impulse);
  for (const auto& w : sums_.wing)
    out.put_vector(w);
  out.put(sums_.belt_work);
  out.put(sums_.absorbed_work);
  out.put(sums_.gravity_work);
  out.put(sums_.belt_impulse);
}

void BeltLoadSampler::read_state(dem::InputArchive& in)
{
  duration_ = in.get<double>();
  in.get_vector(sums_.impulse, sums_.impulse.size(), "belt load impulses");
  for (auto& w : sums_.wing)
    in.get_vector(w, w.size(), "wing pressure bins");
  sums_.belt_work = in.get<double>();
  sums_.absorbed_work = in.get<double>();
  sums_.gravity_work = in.get<double>();
  sums_.belt_impulse = in.get<dem::Vec3>();
  unsummed_.clear();
}

} // namespace beltsim::coupling
