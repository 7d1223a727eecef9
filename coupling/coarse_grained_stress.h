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
  CoarseGrainedStress(std::vector<StressProbe> probes, std::size_t bins_along, double period,
                      double kernel_width);

  // Adds one sample of the DEM's current contacts; the DEM must have kept its pair forces for the
  // step just taken (DemSystem::keep_pair_forces).
  void sample(const dem::DemSystem& dem, const BeltWaveMotion& motion);
  void reset();
  // Adds the samples of another accumulator over the same probes and bins.
  void merge(const CoarseGrainedStress& other);
  std::size_t samples() const { return samples_; }
  std::size_t probes() const { return probes_.size(); }
  std::size_t bins() const { return bins_; }
  // Mean stress over the samples at probe p in bin b [Pa].
  dem::Mat3 mean(std::size_t p, std::size_t b) const;
  // sigma_yy / sigma_zz: the lateral-to-vertical stress ratio K.
  double lateral_ratio(std::size_t p, std::size_t b) const;

private:
  // Adds f (x) branch along the segment from `from` (at s = 0) to `to`, with 3-point Gauss.
  void add_branch(const dem::Vec3& force, const dem::Vec3& from, const dem::Vec3& to,
                  const BeltWaveMotion& motion, double t);

  std::vector<StressProbe> probes_;
  std::size_t bins_;
  double period_, width_, norm_;
  std::vector<dem::Mat3> sum_; // [probe * bins + bin]
  std::size_t samples_ = 0;
};

} // namespace beltsim::coupling
