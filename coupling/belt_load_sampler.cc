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
  impulse_.assign(fe.n_vertices(), dem::Vec3::Zero());
  for (auto& w : wing_)
    w.assign(bins_.along * static_cast<std::size_t>(wall.spans()) * n_across_, 0.0);
}

void BeltLoadSampler::reset()
{
  duration_ = 0.0;
  std::fill(impulse_.begin(), impulse_.end(), dem::Vec3::Zero());
  for (auto& w : wing_)
    std::fill(w.begin(), w.end(), 0.0);
  belt_work_ = absorbed_work_ = gravity_work_ = 0.0;
  belt_impulse_.setZero();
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
  absorbed_work_ -= c.contact_power * c.dt;
  // A bed that still compacts (or swells) turns potential energy into dissipation.
  double gravity_power = 0.0;
  for (std::size_t i = 0; i < c.particles.n_owned(); ++i)
    gravity_power += c.particles.mass[i] * gravity_.dot(c.particles.v[i]);
  gravity_work_ += gravity_power * c.dt;
  const dem::TriangleMesh& mesh = c.walls.mesh(wall_id_);
  const double a = wall_.period(), row = a / static_cast<double>(fe_rows_);
  const double bin_x = a / static_cast<double>(bins_.along);
  const std::size_t box_bins = bins_.along * static_cast<std::size_t>(wall_.spans());
  c.wall_contacts.for_each([&](const dem::WallContactRecord& r) {
    if (r.wall != wall_id_)
      return;
    const dem::Vec3 on_belt = -r.force;
    belt_work_ += r.force.dot(r.wall_velocity) * c.dt;
    belt_impulse_ += on_belt * c.dt;
    // To the FE vertices: barycentric across the triangle, linear between the FE rows that
    // enclose each corner's lab-frame position.
    const std::array<int, 3>& tri = mesh.triangle(static_cast<std::size_t>(r.triangle));
    for (int k = 0; k < 3; ++k) {
      const std::size_t v = static_cast<std::size_t>(tri[k]);
      const double f = motion_.lab_x(wall_.material_x(v), c.time) / row;
      const std::size_t i0 = static_cast<std::size_t>(f) % fe_rows_, i1 = (i0 + 1) % fe_rows_;
      const double t = f - std::floor(f), w = r.bary[k] * c.dt;
      const std::size_t j = wall_.column(v);
      impulse_[i0 * fe_columns_ + j] += (1.0 - t) * w * on_belt;
      impulse_[i1 * fe_columns_ + j] += t * w * on_belt;
    }
    int wing = 0;
    const double s = up_wing(r.reference_point, wing);
    if (s < 0.0 || s >= bins_.across_width * static_cast<double>(n_across_))
      return;
    const double x = motion_.box_x(r.reference_point.x(), c.time);
    const std::size_t ix = std::min(box_bins - 1, static_cast<std::size_t>(x / bin_x));
    const std::size_t is = static_cast<std::size_t>(s / bins_.across_width);
    wing_[static_cast<std::size_t>(wing)][ix * n_across_ + is] += r.normal_force * c.dt;
  });
}

BeltLoadWindow BeltLoadSampler::window() const
{
  BeltLoadWindow w;
  w.duration = duration_;
  if (duration_ <= 0.0)
    return w;
  const double inv = 1.0 / duration_;
  // The FE solves one span: it takes the mean of the spans.  The twin row (x = a) carries
  // nothing: the FE ties it to the first.
  const double per_span = inv / static_cast<double>(wall_.spans());
  w.loads.forces.assign((fe_rows_ + 1) * fe_columns_, Eigen::Vector3d::Zero());
  for (std::size_t k = 0; k < impulse_.size() && k < fe_rows_ * fe_columns_; ++k)
    w.loads.forces[k] = impulse_[k] * per_span;
  const double bin_area = wall_.period() / static_cast<double>(bins_.along) * bins_.across_width;
  for (int s = 0; s < 2; ++s) {
    w.wing_pressure[s].resize(wing_[s].size());
    for (std::size_t k = 0; k < wing_[s].size(); ++k)
      w.wing_pressure[s][k] = wing_[s][k] * inv / bin_area;
  }
  w.belt_power = belt_work_ * inv;
  w.absorbed_power = absorbed_work_ * inv;
  w.gravity_power = gravity_work_ * inv;
  w.belt_force = belt_impulse_ * inv;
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

void BeltLoadSampler::write_state(dem::OutputArchive& out) const
{
  out.put(duration_);
  out.put_vector(impulse_);
  for (const auto& w : wing_)
    out.put_vector(w);
  out.put(belt_work_);
  out.put(absorbed_work_);
  out.put(gravity_work_);
  out.put(belt_impulse_);
}

void BeltLoadSampler::read_state(dem::InputArchive& in)
{
  duration_ = in.get<double>();
  in.get_vector(impulse_, impulse_.size(), "belt load impulses");
  for (auto& w : wing_)
    in.get_vector(w, w.size(), "wing pressure bins");
  belt_work_ = in.get<double>();
  absorbed_work_ = in.get<double>();
  gravity_work_ = in.get<double>();
  belt_impulse_ = in.get<dem::Vec3>();
}

} // namespace beltsim::coupling
