#include "dem/neighbour/verlet_list.h"

#include "dem/core/parallel.h"

#include <algorithm>
#include <omp.h>

namespace beltsim::dem {

namespace {

std::pair<std::int64_t, std::int64_t> key(std::int64_t a, std::int64_t b)
{
  return a < b ? std::pair{a, b} : std::pair{b, a};
}

bool entry_less(const VerletList::Entry& x, const VerletList::Entry& y)
{
  return key(x.a, x.b) < key(y.a, y.b);
}

} // namespace

double VerletList::max_displacement(const ParticleStore& p) const
{
  if (x_at_build_.size() != p.n_owned())
    return 1e300;
  double m2 = 0.0;
  const std::size_t n = p.n_owned();
#pragma omp parallel for reduction(max : m2) schedule(static) num_threads(threads_for(n))
  for (std::size_t i = 0; i < n; ++i)
    m2 = std::max(m2, (p.x[i] - x_at_build_[i]).squaredNorm());
  return std::sqrt(m2);
}

std::vector<VerletList::Entry> VerletList::touching_entries(const ParticleStore& p) const
{
  std::vector<Entry> out;
  for (std::size_t i = 0; i < n_rows(); ++i)
    for (std::size_t k = offsets_[i]; k < offsets_[i + 1]; ++k)
      if (touching_[k])
        out.push_back({p.id[i], p.id[partner_[k]], {tangential_[k], rolling_[k], true}});
  std::sort(out.begin(), out.end(), entry_less);
  return out;
}

void VerletList::set_pending_history(std::vector<Entry> entries)
{
  return_history(std::move(entries));
  pending_given_ = true;
}

void VerletList::return_history(std::vector<Entry> entries)
{
  std::sort(entries.begin(), entries.end(), entry_less);
  pending_ = std::move(entries);
}

void VerletList::capture_history(const ParticleStore& p)
{
  if (!pending_given_)
    pending_ = touching_entries(p);
  pending_given_ = false;
}

void VerletList::build(const ParticleStore& p, double skin)
{
  skin_ = skin;
  const std::size_t n = p.size(), n_owned = p.n_owned();
  double r_max = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    r_max = std::max(r_max, p.radius[i]);
  cells_.build(p.x, n, std::max(2.0 * r_max + skin, 1e-12));

  // Rows of owned particles only: ghost-ghost pairs are never needed.
  const int n_threads = threads_for(n_owned);
  std::vector<std::vector<std::size_t>> part(n_threads), counts(n_threads);
#pragma omp parallel num_threads(n_threads)
  {
    const int t = omp_get_thread_num();
    const std::size_t begin = n_owned * t / n_threads, end = n_owned * (t + 1) / n_threads;
    auto& out = part[t];
    auto& cnt = counts[t];
    const auto dims = cells_.dims();
    const auto& members = cells_.members();
    for (std::size_t i = begin; i < end; ++i) {
      const std::size_t before = out.size();
      const auto c = cells_.coords(p.x[i]);
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int cx = c[0] + dx, cy = c[1] + dy, cz = c[2] + dz;
            if (cx < 0 || cy < 0 || cz < 0 || cx >= dims[0] || cy >= dims[1] || cz >= dims[2])
              continue;
            const std::size_t cell = cells_.index(cx, cy, cz);
            for (std::size_t m = cells_.cell_begin(cell); m < cells_.cell_begin(cell + 1); ++m) {
              const std::size_t j = members[m];
              if (j <= i)
                continue;
              if (j >= n_owned) {
                // Of the two images of a pair (periodic, or one on each rank) keep the one whose
                // owned particle has the smaller id, and never a particle's own image.
                if (!(p.id[i] < p.id[j]))
                  continue;
              }
              const double cut = p.radius[i] + p.radius[j] + skin;
              if ((p.x[i] - p.x[j]).squaredNorm() < cut * cut)
                out.push_back(j);
            }
          }
      std::sort(out.begin() + static_cast<std::ptrdiff_t>(before), out.end());
      cnt.push_back(out.size() - before);
    }
  }
  offsets_.assign(n_owned + 1, 0);
  partner_.clear();
  std::size_t row = 0;
  for (int t = 0; t < n_threads; ++t) {
    for (std::size_t c : counts[t]) {
      offsets_[row + 1] = offsets_[row] + c;
      ++row;
    }
    partner_.insert(partner_.end(), part[t].begin(), part[t].end());
  }
  tangential_.assign(partner_.size(), Vec3::Zero());
  rolling_.assign(partner_.size(), Vec3::Zero());
  touching_.assign(partner_.size(), 0);
  apply_pending(p);
  x_at_build_.assign(p.x.begin(), p.x.begin() + static_cast<std::ptrdiff_t>(n_owned));
  ++builds_;
}

void VerletList::apply_pending(const ParticleStore& p)
{
  if (pending_.empty())
    return;
  // pending_ is sorted by (smaller id, larger id): index its runs by the smaller id, so that a
  // listed pair finds its history among the few entries of one particle instead of by a binary
  // search over all of them.
  const std::int64_t id_lo = key(pending_.front().a, pending_.front().b).first,
                     id_hi = key(pending_.back().a, pending_.back().b).first;
  std::vector<std::size_t> run(static_cast<std::size_t>(id_hi - id_lo) + 2, 0);
  for (const Entry& e : pending_)
    ++run[static_cast<std::size_t>(key(e.a, e.b).first - id_lo) + 1];
  for (std::size_t k = 1; k < run.size(); ++k)
    run[k] += run[k - 1];

  const std::size_t rows = n_rows();
#pragma omp parallel for schedule(static) num_threads(threads_for(rows))
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t k = offsets_[i]; k < offsets_[i + 1]; ++k) {
      const std::int64_t a = p.id[i], b = p.id[partner_[k]];
      const auto [lo, hi] = key(a, b);
      if (lo < id_lo || lo > id_hi)
        continue;
      const std::size_t first = run[lo - id_lo], last = run[lo - id_lo + 1];
      for (std::size_t m = first; m < last; ++m) {
        const Entry& e = pending_[m];
        if (key(e.a, e.b).second != hi)
          continue;
        // Listed the other way round, the history changes sign.
        const double sign = e.a == a ? 1.0 : -1.0;
        tangential_[k] = sign * e.h.tangential;
        rolling_[k] = sign * e.h.rolling;
        touching_[k] = e.h.touching;
        break;
      }
    }
  pending_.clear();
}

} // namespace beltsim::dem
