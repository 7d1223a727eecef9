#pragma once

#include <cstddef>
#include <vector>

namespace beltsim::dem {

// Cuts a loop over items of estimated cost into one contiguous range per thread, so that the
// threads finish together.  Estimates are never exact (a particle near a mesh wall costs more than
// one near a plane, and the cores of a shared machine run at different speeds), so each thread's
// share of the estimated cost follows the rate it reached on the previous calls.  The cuts depend
// on timings: only for loops whose results do not depend on the partition.
class AdaptivePartition
{
public:
  // Cuts items [0, n) of estimated cost cost(k) among n_threads threads: thread t takes
  // [cuts[t], cuts[t + 1]).
  template <class Cost>
  const std::vector<std::size_t>& cut(std::size_t n, int n_threads, Cost cost);
  // Thread t's time for its range of the last cut() [s]; call from inside the parallel region.
  void record(int t, double seconds) { seconds_[t] = seconds; }
  // Fraction of the estimated cost that thread t is given.
  double share(int t) const { return share_[t]; }

private:
  // Starts a cut: resets the shares for a new thread count, else moves them towards the rates
  // of the last call.
  void prepare(int n_threads);

  std::vector<double> share_;
  std::vector<double> cost_, seconds_; // per thread, of the last cut()
  std::vector<std::size_t> cuts_;
};

template <class Cost>
const std::vector<std::size_t>& AdaptivePartition::cut(std::size_t n, int n_threads, Cost cost)
{
  prepare(n_threads);
  double total = 0.0;
  for (std::size_t k = 0; k < n; ++k)
    total += cost(k);
  cuts_.assign(share_.size() + 1, n);
  std::size_t k = 0;
  double sum = 0.0, target = 0.0;
  for (std::size_t t = 0; t < share_.size(); ++t) {
    const bool last = t + 1 == share_.size();
    target += share_[t] * total;
    cuts_[t] = k;
    const double before = sum;
    for (; k < n && (last || sum < target); ++k)
      sum += cost(k);
    cost_[t] = sum - before;
    seconds_[t] = 0.0;
  }
  return cuts_;
}

} // namespace beltsim::dem
