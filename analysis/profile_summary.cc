#include "analysis/profile_summary.h"

#include <stdexcept>

namespace beltsim::analysis {

ProfileSummary summarise_profile(const std::vector<double>& centres,
                                 const std::vector<double>& pressure, double loaded_length)
{
  ProfileSummary s;
  double sum = 0.0;
  int n = 0;
  for (std::size_t b = 0; b < centres.size() && centres[b] < loaded_length; ++b) {
    sum += pressure[b];
    ++n;
    if (n == 1 || pressure[b] > s.max_pressure) {
      s.max_pressure = pressure[b];
      s.peak_distance = centres[b];
    }
  }
  if (n == 0)
    throw std::invalid_argument("load profile: no bin lies within the loaded length");
  s.mean_pressure = sum / n;
  s.peak_fraction = s.peak_distance / loaded_length;
  return s;
}

} // namespace beltsim::analysis
