#include "analysis/series.h"

#include <algorithm>

namespace beltsim::analysis {

Series at_interval_midpoints(Series s, double interval)
{
  for (double& t : s.time)
    t -= 0.5 * interval;
  return s;
}

std::vector<double> mean_of(const std::vector<double>& a, const std::vector<double>& b)
{
  std::vector<double> m(std::min(a.size(), b.size()));
  for (std::size_t i = 0; i < m.size(); ++i)
    m[i] = 0.5 * (a[i] + b[i]);
  return m;
}

Series mean_of(const Series& a, const Series& b, std::string name)
{
  Series m{std::move(name), a.time, mean_of(a.value, b.value)};
  m.time.resize(m.value.size());
  return m;
}

} // namespace beltsim::analysis
