#include "dem/system/force_buffers.h"

#include <algorithm>

namespace beltsim::dem {

void ForceBuffers::setup(int n_threads, const VerletList& list, const ParticleStore& p)
{
  if (list.builds() == list_build_ && static_cast<int>(spill_.size()) == n_threads &&
      p.size() == n_)
    return;
  list_build_ = list.builds();
  const std::size_t rows = list.n_rows();
  n_owned_ = p.n_owned();
  n_ = p.size();

  // Equal expected cost per thread: a touching pair costs several times a listed one that is not,
  // and rows near a free surface or a wall have fewer partners.  The touching flags are those of
  // the build (history carried over), close enough until the next build.
  constexpr std::size_t touching_cost = 4; // in units of a listed pair that does not touch
  std::vector<std::size_t> row_cost(rows);
  std::size_t total = 0;
  for (std::size_t i = 0; i < rows; ++i) {
    std::size_t c = 0;
    for (std::size_t k = list.row_begin(i); k < list.row_end(i); ++k)
      c += 1 + (list.touching(k) ? touching_cost : 0);
    row_cost[i] = c;
    total += c;
  }
  row_begin_.assign(n_threads + 1, rows);
  row_begin_[0] = 0;
  std::size_t row = 0, sum = 0;
  for (int t = 1; t < n_threads; ++t) {
    const std::size_t target = total * static_cast<std::size_t>(t) / n_threads;
    for (; row < rows && sum < target; ++row)
      sum += row_cost[row];
    row_begin_[t] = row;
  }

  spill_.resize(n_threads);
  for (int t = 0; t < n_threads; ++t) {
    Spill& s = spill_[t];
    s.force.resize(n_ - end(t));
    s.torque.resize(n_ - end(t));
    std::size_t top = end(t);
    for (std::size_t k = list.row_begin(begin(t)); k < list.row_begin(end(t)); ++k)
      if (const std::size_t j = list.partner(k); j < n_owned_)
        top = std::max(top, j + 1);
    s.owned_top = top - end(t);
  }
}

void ForceBuffers::start(int t, ParticleStore& p)
{
  std::fill(p.force.begin() + begin(t), p.force.begin() + end(t), Vec3::Zero());
  std::fill(p.torque.begin() + begin(t), p.torque.begin() + end(t), Vec3::Zero());
  // The spill window: owned partners above this thread's rows, then the ghosts.
  Spill& s = spill_[t];
  const std::size_t ghosts = n_owned_ - end(t);
  std::fill(s.force.begin(), s.force.begin() + s.owned_top, Vec3::Zero());
  std::fill(s.torque.begin(), s.torque.begin() + s.owned_top, Vec3::Zero());
  std::fill(s.force.begin() + ghosts, s.force.end(), Vec3::Zero());
  std::fill(s.torque.begin() + ghosts, s.torque.end(), Vec3::Zero());
}

void ForceBuffers::finish(int t, ParticleStore& p) const
{
  const int n_threads = static_cast<int>(spill_.size());
  for (int s = 0; s < t; ++s) {
    const Spill& sp = spill_[s];
    const std::size_t lo = std::max(begin(t), end(s)), hi = std::min(end(t), end(s) + sp.owned_top);
    for (std::size_t j = lo; j < hi; ++j) {
      p.force[j] += sp.force[j - end(s)];
      p.torque[j] += sp.torque[j - end(s)];
    }
  }
  // Ghost slots are written by no thread directly: each thread sums a share of them.
  const std::size_t n_ghosts = n_ - n_owned_;
  const std::size_t g0 = n_owned_ + n_ghosts * static_cast<std::size_t>(t) / n_threads,
                    g1 = n_owned_ + n_ghosts * static_cast<std::size_t>(t + 1) / n_threads;
  for (std::size_t g = g0; g < g1; ++g) {
    Vec3 f = Vec3::Zero(), tq = Vec3::Zero();
    for (int s = 0; s < n_threads; ++s) {
      f += spill_[s].force[g - end(s)];
      tq += spill_[s].torque[g - end(s)];
    }
    p.force[g] = f;
    p.torque[g] = tq;
  }
}

} // namespace beltsim::dem
