#include "dem/mpi/slab_balance.h"

#include <algorithm>
#include <stdexcept>

namespace beltsim::dem::mpi {

std::vector<double> balanced_faces(const std::vector<double>& faces, std::span<const double> counts,
                                   double min_width)
{
  if (faces.size() < 2 || counts.empty())
    throw std::invalid_argument("balanced_faces: need two faces and one bin");
  const int ranks = static_cast<int>(faces.size()) - 1;
  const double lo = faces.front(), hi = faces.back(), bin = (hi - lo) / counts.size();
  double total = 0.0;
  for (double c : counts)
    total += c;
  if (total <= 0.0 || hi - lo < ranks * min_width)
    return faces;
  std::vector<double> out = faces;
  double below = 0.0; // particles in the bins before b
  std::size_t b = 0;
  for (int r = 1; r < ranks; ++r) {
    const double target = total * r / ranks;
    while (b + 1 < counts.size() && below + counts[b] < target)
      below += counts[b++];
    const double inside =
        counts[b] > 0.0 ? std::clamp((target - below) / counts[b], 0.0, 1.0) : 0.0;
    out[r] = lo + (static_cast<double>(b) + inside) * bin;
  }
  // Upwards, then downwards: every slab at least min_width, the outer faces fixed.
  for (int r = 1; r < ranks; ++r)
    out[r] = std::max(out[r], out[r - 1] + min_width);
  for (int r = ranks - 1; r >= 1; --r)
    out[r] = std::min(out[r], out[r + 1] - min_width);
  return out;
}

} // namespace beltsim::dem::mpi
