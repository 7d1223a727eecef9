#pragma once

#include "dem/sensors/sensor.h"

namespace beltsim::dem {

// When a load profile accumulates: a time window, optionally restricted to a phase band of an
// oscillation (e.g. the open and the closed state of the rig).
struct ProfileWindow
{
  std::string name;
  double t_begin = 0.0;
  double t_end = 1e300;
  double frequency = 0.0;         // 0: every step of [t_begin, t_end]
  double phase_centre = 0.0;      // cycle fraction of frac(f t) at the band centre, [0, 1)
  double phase_half_width = 0.05; // half band width in cycles

  bool active(double t) const;
};

struct LoadProfileSettings
{
  std::string name = "profile";
  int wall = 0;
  Vec3 origin = Vec3::Zero();     // reference frame of the wall, e.g. the idler junction
  Vec3 direction = Vec3::UnitX(); // binning direction, e.g. along the wing
  double bin_width = 0.01;
  int n_bins = 19;
  double lateral_width = 0.065; // extent across the direction, for the bin area
  std::vector<ProfileWindow> windows;
};

// Normal pressure on a wall binned along a direction and averaged over windows.
class LoadProfile final : public Sensor
{
public:
  explicit LoadProfile(const LoadProfileSettings& s);
  std::string name() const override { return s_.name; }
  void record(const SensorContext& c) override;
  std::vector<const TimeSeries*> series() const override { return {}; }
  void write_state(OutputArchive& out) const override;
  void read_state(InputArchive& in) override;
  // Mean pressure [Pa] per bin over the steps of window w.
  std::vector<double> pressure(std::size_t w) const;
  // Bin centres, distance from the origin [m].
  std::vector<double> bin_centres() const;
  const LoadProfileSettings& settings() const { return s_; }
  double accumulated_time(std::size_t w) const { return time_[w]; }

private:
  LoadProfileSettings s_;
  std::vector<std::vector<double>> force_time_; // per window and bin [N s]
  std::vector<double> time_;
};

} // namespace beltsim::dem
