#pragma once

#include "dem/sensors/sensor.h"

namespace beltsim::dem {

// A rectangle on a wall surface, given in the wall's reference frame (for a mesh: its unmoved,
// undeformed position), e.g. a 55 x 55 mm pad on a rig side.
struct PressurePadSettings
{
  std::string name = "pad";
  int wall = 0;
  Vec3 centre = Vec3::Zero();
  Vec3 axis_u = Vec3::UnitX(); // in-surface unit axes
  Vec3 axis_v = Vec3::UnitY();
  double length_u = 0.055;
  double length_v = 0.055;
  double interval = 1e-3; // sampling interval [s]; each sample is the mean over the interval
};

// Normal force of the particles on the pad divided by its area, as a time series [Pa].
class PressurePad final : public Sensor
{
public:
  explicit PressurePad(const PressurePadSettings& s);
  std::string name() const override { return s_.name; }
  void record(const SensorContext& c) override;
  std::vector<const TimeSeries*> series() const override { return {&pressure_}; }
  void write_state(OutputArchive& out) const override;
  void read_state(InputArchive& in) override;
  const TimeSeries& pressure() const { return pressure_; }
  bool contains(const Vec3& reference_point) const;

private:
  PressurePadSettings s_;
  TimeSeries pressure_;
  // Integral over the current interval of the normal force, of all ranks [N s].
  double force_time_ = 0.0;
  double elapsed_ = 0.0;
};

} // namespace beltsim::dem
