#pragma once
// A plain sampled signal and the element-wise operations the reductions build on.  It names no
// sensor or simulation type: recordings of the rig, of other runs or of the laboratory all come
// as vectors of times and values.

#include <string>
#include <vector>

namespace beltsim::analysis {

struct Series
{
  std::string name;
  std::vector<double> time; // [s]
  std::vector<double> value;
};

// Samples that are means over the `interval` [s] ending at their time stamps (as sensors that
// accumulate between samples record them), stamped instead at the interval mid-points, the time
// such a mean stands for.
Series at_interval_midpoints(Series s, double interval);

// Element-wise mean of two vectors over their common length.
std::vector<double> mean_of(const std::vector<double>& a, const std::vector<double>& b);

// Element-wise mean of two series sampled at the same times, over their common length, with the
// times of `a`.
Series mean_of(const Series& a, const Series& b, std::string name);

} // namespace beltsim::analysis
