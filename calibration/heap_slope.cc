#include "calibration/heap_slope.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace beltsim::calibration {

HeapSlope fit_heap_slope(const std::vector<dem::Vec3>& x, const std::vector<double>& radius,
                         const dem::Vec3& axis, double floor_z, double bin_width, int sectors)
{
  // Highest particle top in each (radial bin, sector) cell.
  std::vector<std::vector<double>> tops; // [bin][sector], −1 where empty
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double dx = x[i].x() - axis.x(), dy = x[i].y() - axis.y();
    const auto bin = static_cast<std::size_t>(std::hypot(dx, dy) / bin_width);
    const double azimuth = std::atan2(dy, dx) + std::numbers::pi;
    const int sector =
        std::min(sectors - 1, static_cast<int>(azimuth / (2 * std::numbers::pi) * sectors));
    if (bin >= tops.size())
      tops.resize(bin + 1, std::vector<double>(sectors, -1.0));
    tops[bin][sector] = std::max(tops[bin][sector], x[i].z() + radius[i] - floor_z);
  }

  // The azimuthal median per bin is the surface profile: it ignores a single
  // particle perched on the surface and a sector where the heap is ragged.
  std::vector<double> rho, profile;
  for (std::size_t bin = 0; bin < tops.size(); ++bin) {
    auto cells = tops[bin];
    std::erase_if(cells, [](double t) { return t < 0.0; });
    if (2 * cells.size() < static_cast<std::size_t>(sectors))
      continue; // fewer than half the sectors reach this far
    std::nth_element(cells.begin(), cells.begin() + cells.size() / 2, cells.end());
    rho.push_back((bin + 0.5) * bin_width);
    profile.push_back(cells[cells.size() / 2]);
  }
  const double height = profile.empty() ? 0.0 : *std::max_element(profile.begin(), profile.end());

  // Least squares of top = a + b ρ over the flank: 20–80 % of the height
  // leaves out the apex or the plateau a short column leaves, and the toe.
  double n = 0, sr = 0, st = 0, srr = 0, srt = 0;
  for (std::size_t k = 0; k < rho.size(); ++k)
    if (profile[k] >= 0.2 * height && profile[k] <= 0.8 * height) {
      n += 1;
      sr += rho[k];
      st += profile[k];
      srr += rho[k] * rho[k];
      srt += rho[k] * profile[k];
    }
  if (n < 4 || n * srr - sr * sr <= 0.0)
    throw HeapTooFlat("heap slope: only " + std::to_string(static_cast<int>(n)) +
                      " radial bins on the flank; the heap is too small to fit");
  const double b = (n * srt - sr * st) / (n * srr - sr * sr);
  const double a = (st - b * sr) / n;
  double squares = 0.0;
  for (std::size_t k = 0; k < rho.size(); ++k)
    if (profile[k] >= 0.2 * height && profile[k] <= 0.8 * height)
      squares += std::pow(profile[k] - (a + b * rho[k]), 2);
  return {std::atan(std::max(0.0, -b)), height, std::sqrt(squares / n), static_cast<int>(n)};
}

} // namespace beltsim::calibration
