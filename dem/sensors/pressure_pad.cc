#include "dem/sensors/pressure_pad.h"

#include <cmath>

namespace beltsim::dem {

PressurePad::PressurePad(const PressurePadSettings& s) : s_(s)
{
  s_.axis_u.normalize();
  s_.axis_v.normalize();
  pressure_.name = s.name;
  pressure_.unit = "Pa";
}

bool PressurePad::contains(const Vec3& p) const
{
  const Vec3 d = p - s_.centre;
  return std::abs(d.dot(s_.axis_u)) <= 0.5 * s_.length_u &&
         std::abs(d.dot(s_.axis_v)) <= 0.5 * s_.length_v;
}

void PressurePad::record(const SensorContext& c)
{
  double force = 0.0;
  c.wall_contacts.for_each([&](const WallContactRecord& r) {
    if (r.wall != s_.wall)
      return;
    if (contains(r.reference_point))
      force += r.normal_force;
  });
  // Summed every step, not at sampling: the interval's impulse so far is then the same on every
  // rank, and a restart file (which holds rank 0's) can continue on any rank count.
  c.sum_over_ranks({&force, 1});
  force_time_ += force * c.dt;
  elapsed_ += c.dt;
  if (elapsed_ >= s_.interval * (1.0 - 1e-9)) {
    pressure_.time.push_back(c.time);
    pressure_.value.push_back(force_time_ / (elapsed_ * s_.length_u * s_.length_v));
    force_time_ = elapsed_ = 0.0;
  }
}

void PressurePad::write_state(OutputArchive& out) const
{
  write_series(out, pressure_);
  out.put(force_time_);
  out.put(elapsed_);
}

void PressurePad::read_state(InputArchive& in)
{
  read_series(in, pressure_);
  force_time_ = in.get<double>();
  elapsed_ = in.get<double>();
}

} // namespace beltsim::dem
