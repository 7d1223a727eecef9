#include "dem/core/adaptive_partition.h"

#include <numeric>

namespace beltsim::dem {

namespace {

// Weight of the last call in the smoothed shares: a step's loop lasts a fraction of a
// millisecond, so one interrupt can double a thread's time; the shares must not follow it.
constexpr double learning_rate = 0.05;

} // namespace

void AdaptivePartition::prepare(int n_threads)
{
  const std::size_t n = static_cast<std::size_t>(n_threads);
  if (share_.size() != n) {
    share_.assign(n, 1.0 / n_threads);
    cost_.assign(n, 0.0);
    seconds_.assign(n, 0.0);
    return;
  }
  std::vector<double> rate(n);
  for (std::size_t t = 0; t < n; ++t) {
    if (!(seconds_[t] > 0.0) || !(cost_[t] > 0.0))
      return; // nothing measured, or a thread had no work: keep the shares
    rate[t] = cost_[t] / seconds_[t];
  }
  const double total = std::accumulate(rate.begin(), rate.end(), 0.0);
  for (std::size_t t = 0; t < n; ++t)
    share_[t] += learning_rate * (rate[t] / total - share_[t]);
}

} // namespace beltsim::dem
