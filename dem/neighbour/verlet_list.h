#pragma once

#include "dem/core/vec3.h"
#include "dem/neighbour/linked_cells.h"
#include "dem/particles/particle_store.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace beltsim::dem {

// Contact history carried by one listed pair, oriented from the row particle i to partner j.
struct PairHistory
{
  Vec3 tangential = Vec3::Zero();
  Vec3 rolling = Vec3::Zero();
  bool touching = false;
};

// Half Verlet list (each pair once, j > i in local order) over owned and ghost particles, built
// with linked cells and a skin.  Pairs of two ghosts are left out, and of the two periodic images
// of one pair only the one whose owned particle has the smaller global id is kept, so every
// physical pair appears once.  Contact history survives rebuilds, re-sorting and periodic wraps
// because it is matched by the pair's global ids.
class VerletList
{
public:
  // Rebuilds the list for cutoff r_i + r_j + skin and records the positions for the
  // displacement criterion.
  void build(const ParticleStore& p, double skin);
  // True once some owned particle moved more than skin/2 since the last build, so that a pair
  // could have closed the skin from both sides.
  bool needs_rebuild(const ParticleStore& p) const { return 2.0 * max_displacement(p) > skin_; }
  double max_displacement(const ParticleStore& p) const;

  std::size_t n_rows() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  std::size_t n_pairs() const { return partner_.size(); }
  std::size_t row_begin(std::size_t i) const { return offsets_[i]; }
  std::size_t row_end(std::size_t i) const { return offsets_[i + 1]; }
  std::size_t partner(std::size_t k) const { return partner_[k]; }
  // Pair history, stored as separate arrays so the force loop streams only what it uses.
  Vec3& tangential(std::size_t k) { return tangential_[k]; }
  Vec3& rolling(std::size_t k) { return rolling_[k]; }
  bool touching(std::size_t k) const { return touching_[k] != 0; }
  void set_touching(std::size_t k, bool t) { touching_[k] = t; }
  // Raw views for the force loop's scan over every listed pair.
  const std::size_t* partners() const { return partner_.data(); }
  unsigned char* touching_flags() { return touching_.data(); }
  // Forgets the history of pair k (its contact ended).
  void clear(std::size_t k)
  {
    tangential_[k].setZero();
    rolling_[k].setZero();
    touching_[k] = 0;
  }
  const LinkedCells& cells() const { return cells_; }
  double skin() const { return skin_; }
  // Number of builds so far: data derived from the list's layout is stale when it changes.
  std::uint64_t builds() const { return builds_; }

  // Remembers the history of the touching pairs by global ids; call before the particles are
  // wrapped, removed or re-sorted, then build().
  void capture_history(const ParticleStore& p);

  // Touching pairs by global ids (id_i, id_j as listed) with their history: restart support.
  struct Entry
  {
    std::int64_t a, b;
    PairHistory h;
  };
  std::vector<Entry> touching_entries(const ParticleStore& p) const;
  // The touching pairs' history as the next build() will see it: a pending one if given (a
  // restart just read, particles just edited), else the list's.
  std::vector<Entry> current_history(const ParticleStore& p) const
  {
    return pending_given_ ? pending_ : touching_entries(p);
  }
  // History to be matched by the next build() (replaces what the current list holds).
  void set_pending_history(std::vector<Entry> entries);
  // Between capture_history() and build(): the captured history, taken out so that a domain
  // decomposition can hand entries to other ranks, and put back (in any order).
  std::vector<Entry> take_history()
  {
    std::vector<Entry> out;
    out.swap(pending_);
    return out;
  }
  void return_history(std::vector<Entry> entries);

private:
  void apply_pending(const ParticleStore& p);

  double skin_ = 0.0;
  LinkedCells cells_;
  std::vector<std::size_t> offsets_;
  std::vector<std::size_t> partner_;
  std::vector<Vec3> tangential_, rolling_;
  std::vector<unsigned char> touching_;
  std::vector<Vec3> x_at_build_;
  // Sorted by (min id, max id); filled from the old list just before a rebuild.
  std::vector<Entry> pending_;
  bool pending_given_ = false;
  std::uint64_t builds_ = 0;
};

} // namespace beltsim::dem
