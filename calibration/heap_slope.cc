#include "calibration/heap_slope.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

namespace beltsim::calibration {

HeapSlope fit_heap_slope(const std::vector<dem::Vec3> &x, const std::vector<double> &radius,
                         const dem::Vec3 &axis, double floor_z, double bin_width, int sectors)
{
  struct SurfacePoint {
    double rho = 0.0;
    double top = -1.0;
  };
  std::map<std::pair<int, int>, SurfacePoint> surface; // (sector, radial bin) → highest top
  double height = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double dx = x[i].x() - axis.x(), dy = x[i].y() - axis.y();
    const double rho = std::hypot(dx, dy);
    const double top = x[i].z() + radius[i] - floor_z;
    const double azimuth = std::atan2(dy, dx) + std::numbers::pi;
    const int sector = std::min(sectors - 1, static_cast<int>(azimuth / (2 * std::numbers::pi) * sectors));
    auto &point = surface[{sector, static_cast<int>(rho / bin_width)}];
    if (top > point.top)
      point = {rho, top};
    height = std::max(height, top);
  }

  // Least squares of top = a + b ρ over the flank.
  double n = 0, sr = 0, st = 0, srr = 0, srt = 0;
  std::vector<SurfacePoint> used;
  for (const auto &[key, p] : surface)
    if (p.top >= 0.2 * height && p.top <= 0.8 * height) {
      used.push_back(p);
      n += 1;
      sr += p.rho;
      st += p.top;
      srr += p.rho * p.rho;
      srt += p.rho * p.top;
    }
  if (used.size() < 6 || n * srr - sr * sr <= 0.0)
    throw std::runtime_error("heap slope: only " + std::to_string(used.size()) +
                             " surface points on the flank; the heap is too small to fit");
  const double b = (n * srt - sr * st) / (n * srr - sr * sr);
  const double a = (st - b * sr) / n;
  double squares = 0.0;
  for (const auto &p : used)
    squares += std::pow(p.top - (a + b * p.rho), 2);
  return {std::atan(std::max(0.0, -b)), height, std::sqrt(squares / n),
          static_cast<int>(used.size())};
}

} // namespace beltsim::calibration
