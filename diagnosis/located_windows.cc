#include "diagnosis/located_windows.h"

#include <algorithm>
#include <cmath>

namespace beltsim::diagnosis {
namespace {

// What differs in the bins [first, first + length) of pad p (circular): the pattern, among
// level, swing and lag, that explains most of the residual over the window widened to at least
// five bins; clipping first if the recording sits at its top there.
std::string window_kind(const CellEstimate& rec, const CellEstimate& sim, int p, int bins,
                        int first, int length)
{
  const auto cell = [&](int b) { return p * bins + ((b % bins) + bins) % bins; };
  double rec_max = -1e300, sim_mean = 0.0;
  for (int b = 0; b < bins; ++b) {
    rec_max = std::max(rec_max, rec.mean[cell(b)]);
    sim_mean += sim.mean[cell(b)] / bins;
  }
  double rec_spread = 0.0;
  for (int b = 0; b < bins; ++b)
    rec_spread = std::max(rec_spread, rec_max - rec.mean[cell(b)]);
  bool clipped = true;
  for (int b = first; b < first + length; ++b)
    clipped = clipped && rec.mean[cell(b)] > rec_max - 0.02 * rec_spread &&
              sim.mean[cell(b)] > rec.mean[cell(b)];
  if (clipped)
    return "clipping";
  const int pad = std::max(0, (5 - length + 1) / 2);
  double best = -1.0;
  std::string kind = "mean level";
  const char* names[] = {"mean level", "swing", "lag"};
  for (int k = 0; k < 3; ++k) {
    double xr = 0.0, xx = 0.0;
    for (int b = first - pad; b < first + length + pad; ++b) {
      const double r = rec.mean[cell(b)] - sim.mean[cell(b)];
      const double x = k == 0   ? 1.0
                       : k == 1 ? sim.mean[cell(b)] - sim_mean
                                : sim.mean[cell(b + 1)] - sim.mean[cell(b - 1)];
      xr += x * r;
      xx += x * x;
    }
    const double explained = xx > 0.0 ? xr * xr / xx : 0.0;
    if (explained > best) {
      best = explained;
      kind = names[k];
    }
  }
  return kind;
}

} // namespace

std::vector<LocatedWindow> locate_windows(const std::vector<double>& z,
                                          const CellEstimate& recording,
                                          const CellEstimate& simulation,
                                          const std::vector<std::string>& pads, int bins)
{
  std::vector<LocatedWindow> out;
  const int n_pads = static_cast<int>(pads.size());
  for (int p = 0; p < n_pads; ++p) {
    const auto hot = [&](int b) {
      return std::abs(z[p * bins + ((b % bins) + bins) % bins]) > located_z;
    };
    // Start at a cold bin so that a window through phase 0 is one window.
    int start = 0;
    while (start < bins && hot(start))
      ++start;
    if (start == bins)
      start = 0; // hot all round: one window over the whole cycle
    for (int i = 0; i < bins;) {
      const int b = start + i;
      if (!hot(b)) {
        ++i;
        continue;
      }
      int length = 0;
      double max_z = 0.0;
      while (i + length < bins && hot(b + length)) {
        const double v = z[p * bins + (b + length) % bins];
        if (std::abs(v) > std::abs(max_z))
          max_z = v;
        ++length;
      }
      out.push_back({pads[p], static_cast<double>(b % bins) / bins,
                     static_cast<double>((b + length) % bins) / bins, max_z,
                     window_kind(recording, simulation, p, bins, b, length)});
      if (length == bins)
        out.back().phase_end = 1.0;
      i += length;
    }
    const double drift_z = z[n_pads * bins + p];
    if (std::abs(drift_z) > located_z)
      out.push_back({pads[p], 0.0, 1.0, drift_z, "drift"});
  }
  return out;
}

} // namespace beltsim::diagnosis
