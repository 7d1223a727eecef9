#include "rig/rig_results.h"

#include "rig/spectrum.h"

namespace beltsim::rig {
namespace {

std::vector<double> mean_of(const std::vector<double>& a, const std::vector<double>& b)
{
  std::vector<double> m(a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    m[i] = 0.5 * (a[i] + b[i]);
  return m;
}

PadResult analyse_pad(std::string name, std::vector<double> time, std::vector<double> pressure,
                      const CycleClock& clock, const MeasurementSettings& m, double interval,
                      int phase_bins)
{
  PadResult r;
  r.name = std::move(name);
  r.time = std::move(time);
  r.pressure = std::move(pressure);
  r.trace = phase_average(r.time, r.pressure, clock, phase_bins);
  r.open_mean = phase_window_mean(r.time, r.pressure, clock, m.open_phase, m.phase_half_width);
  r.closed_mean = phase_window_mean(r.time, r.pressure, clock, m.closed_phase, m.phase_half_width);
  std::vector<double> used;
  for (std::size_t i = 0; i < r.time.size(); ++i)
    if (clock.used(r.time[i]))
      used.push_back(r.pressure[i]);
  r.dominant_frequency = dominant_frequency(used, interval);
  return r;
}

} // namespace

RigResults analyse_rig(const RigSimulation& sim, int phase_bins)
{
  const RigSettings& s = sim.settings();
  const CycleClock clock = sim.clock();
  const double interval = s.pads.sample_interval;
  RigResults out;
  // Each sample is the mean over the interval that ends at its time stamp.
  for (std::size_t k = 0; k < sim.pads().size(); ++k) {
    const RigPad& pad = sim.pads()[k];
    const dem::TimeSeries series = sim.pad_series(k);
    std::vector<double> mid(series.time);
    for (double& t : mid)
      t -= 0.5 * interval;
    out.pads.push_back(
        analyse_pad(pad.name, mid, series.value, clock, s.measurement, interval, phase_bins));
  }
  // Both sides together, as the LIGGGHTS reference and the paper's single curves.
  const std::size_t n_per_side = out.pads.size() / 2;
  for (std::size_t k = 0; k < n_per_side; ++k) {
    const PadResult& left = out.pads[k];
    const PadResult& right = out.pads[k + n_per_side];
    const std::size_t n = std::min(left.pressure.size(), right.pressure.size());
    std::vector<double> t(left.time.begin(), left.time.begin() + n);
    std::vector<double> both =
        mean_of(std::vector<double>(left.pressure.begin(), left.pressure.begin() + n),
                std::vector<double>(right.pressure.begin(), right.pressure.begin() + n));
    const std::string position = left.name.substr(left.name.find(' ') + 1);
    out.pads.push_back(analyse_pad(position, t, both, clock, s.measurement, interval, phase_bins));
  }
  out.cycles_used = out.pads.empty() ? 0 : out.pads.front().trace.cycles;

  ProfileResult& p = out.profile;
  p.distance = sim.profile(Panel::left_wing)->bin_centres();
  p.left_closed = sim.profile_pressure(Panel::left_wing, 0);
  p.left_open = sim.profile_pressure(Panel::left_wing, 1);
  p.right_closed = sim.profile_pressure(Panel::right_wing, 0);
  p.right_open = sim.profile_pressure(Panel::right_wing, 1);
  p.open = mean_of(p.left_open, p.right_open);
  p.closed = mean_of(p.left_closed, p.right_closed);
  const double L = s.geometry.trough.loaded_wing_length;
  p.open_summary = summarise_profile(p.distance, p.open, L);
  p.closed_summary = summarise_profile(p.distance, p.closed, L);
  return out;
}

} // namespace beltsim::rig
