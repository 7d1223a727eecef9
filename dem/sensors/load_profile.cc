#include "dem/sensors/load_profile.h"

#include <cmath>
#include <stdexcept>

namespace beltsim::dem {

bool ProfileWindow::active(double t) const
{
  if (t < t_begin || t > t_end)
    return false;
  if (frequency == 0.0)
    return true;
  const double phase = frequency * t - std::floor(frequency * t);
  double d = std::abs(phase - phase_centre);
  d = std::min(d, 1.0 - d); // circular distance in cycles
  return d <= phase_half_width;
}

LoadProfile::LoadProfile(const LoadProfileSettings& s)
    : s_(s), force_time_(s.windows.size(), std::vector<double>(s.n_bins, 0.0)),
      time_(s.windows.size(), 0.0)
{
  s_.direction.normalize();
}

void LoadProfile::record(const SensorContext& c)
{
  std::vector<std::size_t> active;
  for (std::size_t w = 0; w < s_.windows.size(); ++w)
    if (s_.windows[w].active(c.time))
      active.push_back(w);
  if (active.empty())
    return;
  std::vector<double> bins(s_.n_bins, 0.0);
  c.wall_contacts.for_each([&](const WallContactRecord& r) {
    if (r.wall != s_.wall)
      return;
    const double s = (r.reference_point - s_.origin).dot(s_.direction);
    const int b = static_cast<int>(std::floor(s / s_.bin_width));
    if (b >= 0 && b < s_.n_bins)
      bins[b] += r.normal_force;
  });
  // Summed every step, as pressure() is read between steps.
  c.sum_over_ranks(bins);
  for (std::size_t w : active) {
    for (int b = 0; b < s_.n_bins; ++b)
      force_time_[w][b] += bins[b] * c.dt;
    time_[w] += c.dt;
  }
}

void LoadProfile::write_state(OutputArchive& out) const
{
  out.put<std::uint64_t>(force_time_.size());
  for (std::size_t w = 0; w < force_time_.size(); ++w) {
    out.put_vector(force_time_[w]);
    out.put(time_[w]);
  }
}

void LoadProfile::read_state(InputArchive& in)
{
  if (in.get<std::uint64_t>() != force_time_.size())
    throw std::runtime_error("restart file: load profile '" + s_.name +
                             "' has another number of windows than the scene");
  for (std::size_t w = 0; w < force_time_.size(); ++w) {
    in.get_vector(force_time_[w], force_time_[w].size(), "load profile bins");
    time_[w] = in.get<double>();
  }
}

std::vector<double> LoadProfile::pressure(std::size_t w) const
{
  std::vector<double> p(s_.n_bins, 0.0);
  if (time_[w] > 0.0)
    for (int b = 0; b < s_.n_bins; ++b)
      p[b] = force_time_[w][b] / (time_[w] * s_.bin_width * s_.lateral_width);
  return p;
}

std::vector<double> LoadProfile::bin_centres() const
{
  std::vector<double> x(s_.n_bins);
  for (int b = 0; b < s_.n_bins; ++b)
    x[b] = (b + 0.5) * s_.bin_width;
  return x;
}

} // namespace beltsim::dem
