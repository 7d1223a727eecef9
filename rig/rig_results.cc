#include "rig/rig_results.h"

namespace beltsim::rig {
namespace {

PadResult analyse_pad(analysis::Series series, const RigRecording& r, int phase_bins)
{
  analysis::CycleStatistics stats = analysis::cycle_statistics(series, r.clock, {r.open, r.closed},
                                                               phase_bins, r.sample_interval);
  PadResult p;
  p.name = std::move(series.name);
  p.time = std::move(series.time);
  p.pressure = std::move(series.value);
  p.trace = std::move(stats.trace);
  p.open_mean = stats.window_means[0];
  p.closed_mean = stats.window_means[1];
  p.dominant_frequency = stats.dominant_frequency;
  return p;
}

} // namespace

RigResults analyse_rig(const RigRecording& recording, int phase_bins)
{
  RigResults out;
  for (const analysis::Series& pad : recording.pads)
    out.pads.push_back(analyse_pad(analysis::at_interval_midpoints(pad, recording.sample_interval),
                                   recording, phase_bins));
  // Both sides together, as the LIGGGHTS reference and the paper's single curves.
  const std::size_t n_per_side = out.pads.size() / 2;
  for (std::size_t k = 0; k < n_per_side; ++k) {
    const PadResult& left = out.pads[k];
    const PadResult& right = out.pads[k + n_per_side];
    const std::string position = left.name.substr(left.name.find(' ') + 1);
    analysis::Series both = analysis::mean_of({left.name, left.time, left.pressure},
                                              {right.name, right.time, right.pressure}, position);
    out.pads.push_back(analyse_pad(std::move(both), recording, phase_bins));
  }
  out.cycles_used = out.pads.empty() ? 0 : out.pads.front().trace.cycles;

  ProfileResult& p = out.profile;
  static_cast<SideProfiles&>(p) = recording.profiles; // the sides as recorded
  p.open = analysis::mean_of(p.left_open, p.right_open);
  p.closed = analysis::mean_of(p.left_closed, p.right_closed);
  p.open_summary = analysis::summarise_profile(p.distance, p.open, recording.loaded_length);
  p.closed_summary = analysis::summarise_profile(p.distance, p.closed, recording.loaded_length);
  return out;
}

} // namespace beltsim::rig
