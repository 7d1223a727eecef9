#pragma once
// Coarse-grained stress of the bulk solid at probe points of the cross-section, in bins along the
// span: the contact part of Weinhart et al. (2012, Powder Technol. 224), which books each
// particle-particle and particle-wall contact along its branch vector and so stays consistent
// next to the belt.  Compression is positive.  The kernel is a Gaussian of standard deviation w in
// (y, z), cut off at 3w and renormalised, times a box over the lab-frame bin in x.  The kinetic
// part (velocity fluctuations) is left out: the carried bulk is quasi-static, its granular
// temperature stresses are orders below the contact stresses.

#include "coupling/belt_wave_motion.h"
#include "dem/system/dem_system.h"

#include <vector>

namespace beltsim::coupling {

struct StressProbe
{
  double y, z; // [m], DEM coordinates of the cross-section
};

class CoarseGrainedStress
{
public:
  // `bins_along` bins over each of `spans` idler spans of length `span_length` in the periodic box.
  CoarseGrainedStress(std::vector<StressProbe> probes, std::size_t bins_along, double span_length,
                      int spans, double kernel_width);

  // Adds one sample of the DEM's current contacts; the DEM must have kept its pair forces for the
  // step just taken (DemSystem::keep_pair_forces).
  void sample(const dem::DemSystem& dem, const BeltWaveMotion& motion);
  void reset();
  // On MPI ranks each rank samples the contacts it computes (each pair and wall contact on one
  // rank): sums the ranks' stresses, so that every rank holds those of all contacts.  Once, after
  // the last sample (collective; nothing when serial).
  void sum_over_ranks(const dem::DemSystem& dem);
  // Adds the samples of another accumulator over the same probes and bins.
  void merge(const CoarseGrainedStress& other);
  std::size_t samples() const { return samples_; }
  std::size_t probes() const { return probes_.size(); }
  std::size_t bins() const { return bins_; } // per span
  int spans() const { return spans_; }
  // Mean stress over the samples at probe p in bin b of span `span` [Pa].
  dem::Mat3 mean(std::size_t p, std::size_t b, int span) const;
  // The same, the mean over the spans.
  dem::Mat3 mean(std::size_t p, std::size_t b) const;
  // sigma_yy / sigma_zz: the lateral-to-vertical stress ratio K, in one span or of the spans' mean.
  double lateral_ratio(std::size_t p, std::size_t b, int span) const;
  double lateral_ratio(std::size_t p, std::size_t b) const;

private:
  // Adds f (x) branch along the segment from `from` (at s = 0) to `to`, with 3-point Gauss.
  void add_branch(const dem::Vec3& force, const dem::Vec3& from, const dem::Vec3& to,
                  const BeltWaveMotion& motion, double t);

  std::vector<StressProbe> probes_;
  std::size_t bins_;
  int spans_;
  double span_length_, width_, norm_;
  std::vector<dem::Mat3> sum_; // [(probe * spans + span) * bins + bin]
  std::size_t samples_ = 0;
};

} // namespace beltsim::coupling
