#pragma once
// Step 3 of the diagnosis, second part: where recording and simulation differ.  Runs of
// neighbouring phase bins of a pad with |z| > 3 become a window, named by what differs there:
// the mean level, the swing (the residual follows the simulated trace about its mean), the lag
// (it follows the trace's phase derivative), or clipping (the recording is flat at its top while
// the simulation rises above it).  A pad whose drift cell has |z| > 3 gets a whole-cycle window
// of kind `drift`.

#include "diagnosis/cell_estimate.h"

#include <string>
#include <vector>

namespace beltsim::diagnosis {

struct LocatedWindow
{
  std::string pad;
  double phase_start = 0.0; // cycle fractions; phase_end < phase_start wraps through 0
  double phase_end = 0.0;
  double max_z = 0.0; // the z of largest magnitude in the window, with its sign
  std::string kind;   // "mean level", "swing", "lag", "clipping" or "drift"
};

inline constexpr double located_z = 3.0;

std::vector<LocatedWindow> locate_windows(const std::vector<double>& z,
                                          const CellEstimate& recording,
                                          const CellEstimate& simulation,
                                          const std::vector<std::string>& pads, int bins);

} // namespace beltsim::diagnosis
