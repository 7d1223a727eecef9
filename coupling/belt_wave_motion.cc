#include "coupling/belt_wave_motion.h"

#include <algorithm>
#include <cmath>

namespace beltsim::coupling {

BeltWaveMotion::BeltWaveMotion(const BeltWall& wall, Frame frame, PeriodicBeltField shape)
    : wall_(wall), frame_(frame), from_(shape), to_(std::move(shape))
{
}

void BeltWaveMotion::ramp_speed(double t0, double ramp, double speed)
{
  const double v_now = this->speed(t0), phase_now = phase(t0);
  t0_ = t0;
  t1_ = t0 + std::max(ramp, 0.0);
  v0_ = v_now;
  v1_ = speed;
  phase0_ = phase_now;
  placed_at_rest_ = false;
}

double BeltWaveMotion::speed(double t) const
{
  if (t <= t0_)
    return v0_;
  if (t >= t1_)
    return v1_;
  return v0_ + (v1_ - v0_) * (t - t0_) / (t1_ - t0_);
}

double BeltWaveMotion::phase(double t) const
{
  if (t <= t0_)
    return phase0_ + v0_ * (t - t0_);
  const double tr = std::min(t, t1_) - t0_;
  const double ramp = t1_ > t0_ ? (v1_ - v0_) * tr * tr / (2.0 * (t1_ - t0_)) : 0.0;
  return phase0_ + v0_ * tr + ramp + v1_ * std::max(0.0, t - t1_);
}

double BeltWaveMotion::box_x(double material_x, double t) const
{
  const double x = frame_ == Frame::belt ? material_x + phase(t) : material_x;
  const double box = wall_.period() * wall_.spans();
  return x - box * std::floor(x / box);
}

double BeltWaveMotion::lab_x(double material_x, double t) const
{
  const double x = box_x(material_x, t), a = wall_.period();
  return x - a * std::floor(x / a);
}

void BeltWaveMotion::blend_to(double t0, double ramp, PeriodicBeltField target)
{
  from_ = shape(t0);
  to_ = std::move(target);
  blend_start_ = t0;
  blend_ramp_ = std::max(ramp, 0.0);
  placed_at_rest_ = false;
}

// Smoothstep: the shape changes with zero rate at both ends of the ramp.
double BeltWaveMotion::blend_fraction(double t) const
{
  if (blend_ramp_ <= 0.0 || t >= blend_start_ + blend_ramp_)
    return 1.0;
  const double s = std::max(0.0, (t - blend_start_) / blend_ramp_);
  return s * s * (3.0 - 2.0 * s);
}

double BeltWaveMotion::blend_rate(double t) const
{
  if (blend_ramp_ <= 0.0 || t <= blend_start_ || t >= blend_start_ + blend_ramp_)
    return 0.0;
  const double s = (t - blend_start_) / blend_ramp_;
  return 6.0 * s * (1.0 - s) / blend_ramp_;
}

PeriodicBeltField BeltWaveMotion::shape(double t) const
{
  return from_.blended(to_, blend_fraction(t));
}

void BeltWaveMotion::place(const dem::MeshMotionContext& c, dem::TriangleMesh& mesh)
{
  // In the lab frame the belt's surface runs along the steady shape.
  mesh.set_surface_velocity(frame_ == Frame::lab ? Vec3(speed(c.time), 0.0, 0.0) : Vec3::Zero());
  const double s = blend_fraction(c.time), rate = blend_rate(c.time);
  const double wave_speed = frame_ == Frame::belt ? speed(c.time) : 0.0;
  const bool blending = s < 1.0;
  // A shape that neither travels nor blends stays where it was placed.
  if (placed_at_rest_ && !blending && wave_speed == 0.0)
    return;
  const std::size_t n = wall_.n_vertices(), columns = wall_.columns();
  x_.resize(n);
  v_.resize(n);
  // The vertices of one row share their material x, so they share the stencil.
  for (std::size_t row = 0; row * columns < n; ++row) {
    const std::size_t first = row * columns;
    const PeriodicBeltField::Stencil st = to_.stencil(lab_x(wall_.material_x(first), c.time));
    for (std::size_t j = 0; j < columns; ++j) {
      Vec3 u = to_.value(st, j), du = to_.x_derivative(st, j);
      Vec3 velocity = Vec3::Zero();
      if (blending) {
        const Vec3 u0 = from_.value(st, j), du0 = from_.x_derivative(st, j);
        velocity = rate * (u - u0);
        u = u0 + s * (u - u0);
        du = du0 + s * (du - du0);
      }
      x_[first + j] = wall_.reference(first + j) + u;
      v_[first + j] = velocity + wave_speed * du;
    }
  }
  mesh.set_vertex_state(x_, v_);
  placed_at_rest_ = !blending && wave_speed == 0.0;
}

void BeltWaveMotion::write_state(dem::OutputArchive& out) const
{
  out.put_tag("belt wave 1");
  for (double v : {blend_start_, blend_ramp_, t0_, t1_, v0_, v1_, phase0_})
    out.put(v);
  out.put_vector(from_.flat());
  out.put_vector(to_.flat());
}

void BeltWaveMotion::read_state(dem::InputArchive& in)
{
  in.expect_tag("belt wave 1");
  for (double* v : {&blend_start_, &blend_ramp_, &t0_, &t1_, &v0_, &v1_, &phase0_})
    *v = in.get<double>();
  from_.set_flat(in.get_vector<double>());
  to_.set_flat(in.get_vector<double>());
  placed_at_rest_ = false;
}

} // namespace beltsim::coupling
