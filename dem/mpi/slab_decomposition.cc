#include "dem/mpi/slab_decomposition.h"

#include "dem/mpi/slab_balance.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace beltsim::dem::mpi {

namespace {

int comm_rank(MPI_Comm comm)
{
  int r = 0;
  MPI_Comm_rank(comm, &r);
  return r;
}

int comm_size(MPI_Comm comm)
{
  int n = 1;
  MPI_Comm_size(comm, &n);
  return n;
}

int lower_neighbour(MPI_Comm comm, bool periodic)
{
  const int r = comm_rank(comm), n = comm_size(comm);
  return r > 0 ? r - 1 : periodic && n > 1 ? n - 1 : MPI_PROC_NULL;
}

int upper_neighbour(MPI_Comm comm, bool periodic)
{
  const int r = comm_rank(comm), n = comm_size(comm);
  return r + 1 < n ? r + 1 : periodic && n > 1 ? 0 : MPI_PROC_NULL;
}

} // namespace

SlabDecomposition::SlabDecomposition(MPI_Comm comm, double x_lower, double x_upper, bool periodic,
                                     int balance_every)
    : rank_(comm_rank(comm)), ranks_(comm_size(comm)), periodic_(periodic),
      balance_every_(balance_every),
      exchange_(comm, lower_neighbour(comm, periodic), upper_neighbour(comm, periodic))
{
  if (!(x_upper > x_lower))
    throw std::invalid_argument("SlabDecomposition: x_upper must exceed x_lower");
  for (int r = 0; r <= ranks_; ++r)
    bounds_.push_back(x_lower + (x_upper - x_lower) * r / ranks_);
  bounds_.back() = x_upper;
}

int SlabDecomposition::owner(double x) const
{
  if (periodic_) {
    const double lo = bounds_.front(), period = bounds_.back() - lo;
    x -= period * std::floor((x - lo) / period);
  }
  const auto face = std::upper_bound(bounds_.begin(), bounds_.end(), x);
  const int r = static_cast<int>(face - bounds_.begin()) - 1;
  return std::clamp(r, 0, ranks_ - 1);
}

Side SlabDecomposition::side_towards(int to) const
{
  if (periodic_)
    return (to - rank_ + ranks_) % ranks_ <= ranks_ / 2 ? upper : lower;
  return to > rank_ ? upper : lower;
}

void SlabDecomposition::max(std::span<double> values) const
{
  exchange_.allreduce(values.data(), static_cast<int>(values.size()), MPI_MAX);
}

void SlabDecomposition::sum(std::span<double> values) const
{
  exchange_.allreduce(values.data(), static_cast<int>(values.size()), MPI_SUM);
}

void SlabDecomposition::broadcast(std::span<double> values, int root) const
{
  exchange_.broadcast(values.data(), static_cast<int>(values.size()), root);
}

std::vector<double> SlabDecomposition::bin_counts(std::span<const double> x) const
{
  // 64 bins per slab resolve a slab's count to a few per cent of it for any packing that is
  // not concentrated in a few bins.
  std::vector<double> counts(64 * static_cast<std::size_t>(ranks_), 0.0);
  const double lo = bounds_.front(), scale = counts.size() / (bounds_.back() - lo);
  for (const double xi : x) {
    const double bin = std::floor((xi - lo) * scale);
    counts[static_cast<std::size_t>(std::clamp(bin, 0.0, counts.size() - 1.0))] += 1.0;
  }
  return counts;
}

void SlabDecomposition::balance(const ParticleStore& p)
{
  std::vector<double> x(p.n_owned());
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = p.x[i].x();
  std::vector<double> counts = bin_counts(x);
  sum(counts);
  bounds_ = balanced_faces(bounds_, counts, halo_width_);
}

void SlabDecomposition::split(std::span<const double> x, double halo)
{
  bounds_ = balanced_faces(bounds_, bin_counts(x), halo);
}

std::vector<std::string> SlabDecomposition::gather(const std::string& bytes) const
{
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::runtime_error("restart file: a rank's part exceeds 2 GiB (use more ranks)");
  const int size = static_cast<int>(bytes.size());
  std::vector<int> sizes(rank_ == 0 ? ranks_ : 0), offsets(sizes.size(), 0);
  MPI_Gather(&size, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, exchange_.comm());
  std::size_t total = 0;
  for (std::size_t r = 0; r < sizes.size(); ++r) {
    if (total > static_cast<std::size_t>(std::numeric_limits<int>::max()))
      throw std::runtime_error("restart file: the ranks' parts exceed 2 GiB");
    offsets[r] = static_cast<int>(total);
    total += static_cast<std::size_t>(sizes[r]);
  }
  std::string all(total, '\0');
  MPI_Gatherv(bytes.data(), size, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR, 0,
              exchange_.comm());
  std::vector<std::string> parts;
  for (std::size_t r = 0; r < sizes.size(); ++r)
    parts.push_back(all.substr(static_cast<std::size_t>(offsets[r]), sizes[r]));
  return parts;
}

void SlabDecomposition::write_state(OutputArchive& out) const
{
  out.put_vector(bounds_);
  out.put<std::int64_t>(rebuilds_);
  out.put(halo_width_);
}

void SlabDecomposition::read_state(InputArchive& in)
{
  std::vector<double> faces;
  in.get_vector(faces, bounds_.size(), "slab faces");
  if (faces.front() != bounds_.front() || faces.back() != bounds_.back())
    throw std::runtime_error("restart file does not match the scene: its slabs span x = " +
                             std::to_string(faces.front()) + " to " + std::to_string(faces.back()) +
                             " m, the scene's " + std::to_string(bounds_.front()) + " to " +
                             std::to_string(bounds_.back()) + " m");
  bounds_ = std::move(faces);
  rebuilds_ = in.get<std::int64_t>();
  halo_width_ = in.get<double>();
}

void SlabDecomposition::migrate(ParticleStore& p, std::vector<VerletList::Entry>& pair_history)
{
  // Faces move at a rebuild, before the migration that then hands the particles on.  The halo
  // is that of the last rebuild: a scene's largest particle and skin stay.
  if (balance_every_ > 0 && halo_width_ > 0.0 && ++rebuilds_ % balance_every_ == 0)
    balance(p);
  const auto destination = [&](const Vec3& x) {
    const int o = owner(x.x());
    return o == rank_ ? -1 : static_cast<int>(side_towards(o));
  };
  // Between rebuilds a particle moves less than half the skin, so one hop suffices; particles
  // placed anywhere (a scene editing positions) take more, at most half the ranks.
  for (int hop = 0; hop <= ranks_; ++hop) {
    double misplaced = 0.0;
    for (std::size_t i = 0; i < p.n_owned(); ++i)
      misplaced += destination(p.x[i]) >= 0 ? 1.0 : 0.0;
    sum({&misplaced, 1});
    if (misplaced == 0.0)
      return;
    migration_.hop(p, pair_history, destination, exchange_);
  }
  throw std::logic_error("SlabDecomposition::migrate: particles did not reach their slabs");
}

void SlabDecomposition::build_halo(ParticleStore& p, double halo)
{
  // Ghosts come from the adjacent slabs only, so a slab must be at least a halo wide.
  double width = bounds_.back() - bounds_.front();
  for (int r = 0; r < ranks_; ++r)
    width = std::min(width, bounds_[r + 1] - bounds_[r]);
  if (width < halo)
    throw TooManyRanks(
        "mpirun -np " + std::to_string(ranks_) + ": too many ranks for this scene; a slab of " +
        std::to_string(width) + " m is narrower than the halo of " + std::to_string(halo) +
        " m (largest contact range + skin); use at most " +
        std::to_string(std::max(1, static_cast<int>((bounds_.back() - bounds_.front()) / halo))) +
        " ranks");
  halo_width_ = halo;
  const double period = bounds_.back() - bounds_.front();
  // Images sent down from rank 0 wrap to the top of the domain, those sent up from the last
  // rank to the bottom.
  const std::array<double, 2> shift{periodic_ && rank_ == 0 ? period : 0.0,
                                    periodic_ && rank_ == ranks_ - 1 ? -period : 0.0};
  halo_.build(p, slab_lower(), slab_upper(), halo, shift, exchange_);
}

void SlabDecomposition::update_halo(ParticleStore& p)
{
  halo_.update(p, exchange_);
}

void SlabDecomposition::fold_halo_forces(ParticleStore& p)
{
  halo_.fold(p, exchange_);
}

} // namespace beltsim::dem::mpi
