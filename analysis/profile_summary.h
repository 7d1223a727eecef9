#pragma once
// The numbers the paper reads off its load profiles (Section 5, Figs 10-12): the maximum and
// the mean normal pressure over the loaded part of the side, and where the maximum lies.

#include <vector>

namespace beltsim::analysis {

struct ProfileSummary
{
  double max_pressure = 0.0;  // [Pa]
  double mean_pressure = 0.0; // over the bins within the loaded length [Pa]
  double peak_distance = 0.0; // centre of the highest bin from the junction [m]
  double peak_fraction = 0.0; // peak_distance / loaded length [-]
};

// `centres` are the bin centres from the junction [m]; bins whose centre lies beyond
// `loaded_length` are ignored (the side above the material edge carries nothing).
ProfileSummary summarise_profile(const std::vector<double>& centres,
                                 const std::vector<double>& pressure, double loaded_length);

} // namespace beltsim::analysis
