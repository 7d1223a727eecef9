#include "rig/rig_findings.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace beltsim::rig {
namespace {

const PadResult& pad(const RigResults& r, const std::string& name)
{
  const auto it = std::find_if(r.pads.begin(), r.pads.end(),
                               [&](const PadResult& p) { return p.name == name; });
  if (it == r.pads.end())
    throw std::logic_error("rig findings: no pad '" + name + "'");
  return *it;
}

} // namespace

std::vector<Finding> paper_findings(const FindingInputs& in)
{
  const ProfileResult& p = in.results.profile;
  const double L = in.loaded_length;
  std::vector<Finding> f;

  // "the maximum normal pressure when the belt is open is in the range of 0.5 to 1.2 kPa"
  f.push_back({"open max in 0.5-1.2 kPa", p.open_summary.max_pressure, 500.0, 1200.0, "Pa"});
  // "good overall correlation" with KH active: the paper gives no number; +-35 % is this
  // project's reading (its DEM maxima of 0.5-1.2 kPa against KH's 0.6-0.9 kPa).
  f.push_back({"open mean / KH active within 35 %", p.open_summary.mean_pressure / in.kh.active,
               0.65, 1.35, "1"});
  // "the maximum active stress occurs towards the idler junction and the minimum active stress
  // occurs at the edge of the free top surface": the peak in the lower half of L, the lowest
  // bin the last one within L.
  f.push_back({"open peak in the lower half", p.open_summary.peak_distance, 0.0, 0.5 * L, "m"});
  std::size_t n = 0; // bins within L
  while (n < p.distance.size() && p.distance[n] < L)
    ++n;
  if (n < 2)
    throw std::logic_error("rig findings: fewer than two profile bins within L");
  const auto lowest = std::min_element(p.open.begin(), p.open.begin() + n) - p.open.begin();
  const double width = p.distance[1] - p.distance[0];
  f.push_back({"open minimum at the free-surface edge", p.distance[lowest], L - width, L, "m"});

  // "lower than the theoretical values ... (significantly lower for magnetite)"; "significantly"
  // read as at most half.
  const double closed_ratio = p.closed_summary.mean_pressure / in.kh.passive;
  f.push_back({"closed mean below KH passive", closed_ratio, 0.0, 1.0, "1"});
  if (in.material == "magnetite")
    f.push_back({"closed mean below half of KH passive", closed_ratio, 0.0, 0.5, "1"});
  // "maximum normal pressure ... when the belt is closed occurs at a distance of 0.04 to 0.06
  // metres from the idler junction"
  f.push_back({"closed peak at 0.04-0.06 m", p.closed_summary.peak_distance, 0.04, 0.06, "m"});

  // Figs 7-9: the bottom pad reads more than the top pad in both states.
  const PadResult &bottom = pad(in.results, "bottom"), &top = pad(in.results, "top");
  f.push_back({"top below bottom pad, open", top.open_mean / bottom.open_mean, 0.0, 1.0, "1"});
  f.push_back(
      {"top below bottom pad, closed", top.closed_mean / bottom.closed_mean, 0.0, 1.0, "1"});

  // Figs 7-9: the pads follow the drive.  The pad furthest off it, within half the spectral
  // resolution 1 / (averaged duration).
  const double half_resolution = 0.5 * in.drive_frequency / std::max(in.results.cycles_used, 1);
  double furthest = in.drive_frequency;
  for (const PadResult& q : in.results.pads)
    if (std::abs(q.dominant_frequency - in.drive_frequency) >
        std::abs(furthest - in.drive_frequency))
      furthest = q.dominant_frequency;
  f.push_back({"pad spectra at the drive frequency", furthest, in.drive_frequency - half_resolution,
               in.drive_frequency + half_resolution, "Hz"});
  return f;
}

} // namespace beltsim::rig
