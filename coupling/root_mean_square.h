#pragma once
// Root-mean-square sizes of vector fields on the belt: the coupling's measure of a shape, a load
// and their changes.

#include "dem/core/vec3.h"

#include <cmath>
#include <vector>

namespace beltsim::coupling {

inline double rms(const std::vector<dem::Vec3>& f)
{
  double sum = 0.0;
  for (const dem::Vec3& v : f)
    sum += v.squaredNorm();
  return f.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(f.size()));
}

// Of a - b; b must be at least as long as a.
inline double rms_difference(const std::vector<dem::Vec3>& a, const std::vector<dem::Vec3>& b)
{
  double sum = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k)
    sum += (a[k] - b.at(k)).squaredNorm();
  return a.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(a.size()));
}

} // namespace beltsim::coupling
