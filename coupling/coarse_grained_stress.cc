#include "coupling/coarse_grained_stress.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace beltsim::coupling {

namespace {

constexpr double cutoff = 3.0; // kernel widths
// 3-point Gauss-Legendre on [0, 1].
constexpr double gauss_s[3] = {0.1127016653792583, 0.5, 0.8872983346207417};
constexpr double gauss_w[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};

double lateral_to_vertical(const dem::Mat3& s)
{
  return s(2, 2) > 0.0 ? s(1, 1) / s(2, 2) : 0.0;
}

} // namespace

CoarseGrainedStress::CoarseGrainedStress(std::vector<StressProbe> probes, std::size_t bins_along,
                                         double span_length, int spans, double kernel_width)
    : probes_(std::move(probes)), bins_(bins_along), spans_(spans), span_length_(span_length),
      width_(kernel_width)
{
  if (bins_ == 0 || spans < 1 || !(span_length > 0.0) || !(kernel_width > 0.0))
    throw std::invalid_argument(
        "CoarseGrainedStress: bins, spans, span length and width must be positive");
  // Gaussian in 2-D cut at 3w (its integral is 1 - exp(-9/2)) and a box of the bin's length.
  const double bin = span_length_ / static_cast<double>(bins_);
  norm_ = 1.0 / (2.0 * std::numbers::pi * width_ * width_ *
                 (1.0 - std::exp(-0.5 * cutoff * cutoff)) * bin);
  reset();
}

void CoarseGrainedStress::reset()
{
  sum_.assign(probes_.size() * static_cast<std::size_t>(spans_) * bins_, dem::Mat3::Zero());
  samples_ = 0;
}

void CoarseGrainedStress::add_branch(const dem::Vec3& force, const dem::Vec3& from,
                                     const dem::Vec3& to, const BeltWaveMotion& motion, double t)
{
  const dem::Vec3 branch = to - from;
  const dem::Mat3 fb = force * branch.transpose();
  const double reach = cutoff * width_ + branch.norm();
  const dem::Vec3 mid = 0.5 * (from + to);
  for (std::size_t p = 0; p < probes_.size(); ++p) {
    const double dy = mid.y() - probes_[p].y, dz = mid.z() - probes_[p].z;
    if (dy * dy + dz * dz > reach * reach)
      continue;
    for (int q = 0; q < 3; ++q) {
      const dem::Vec3 r = from + gauss_s[q] * branch;
      const double ey = r.y() - probes_[p].y, ez = r.z() - probes_[p].z;
      const double d2 = (ey * ey + ez * ez) / (width_ * width_);
      if (d2 > cutoff * cutoff)
        continue;
      const std::size_t box_bins = static_cast<std::size_t>(spans_) * bins_;
      const double x = motion.box_x(r.x(), t) / span_length_ * static_cast<double>(bins_);
      const std::size_t b = std::min(box_bins - 1, static_cast<std::size_t>(x));
      sum_[p * box_bins + b] += gauss_w[q] * norm_ * std::exp(-0.5 * d2) * fb;
    }
  }
}

void CoarseGrainedStress::sample(const dem::DemSystem& dem, const BeltWaveMotion& motion)
{
  const dem::ParticleStore& p = dem.particles();
  const dem::VerletList& list = dem.neighbours();
  const std::vector<dem::Vec3>& f = dem.pair_forces();
  if (f.size() != list.n_pairs())
    throw std::logic_error("CoarseGrainedStress: the DEM did not keep its pair forces");
  const double t = dem.time();
  // A compressive contact pushes i away from j: f along x_i - x_j, so f (x) (x_i - x_j) > 0.
  for (std::size_t i = 0; i < list.n_rows(); ++i)
    for (std::size_t k = list.row_begin(i); k < list.row_end(i); ++k)
      if (f[k].squaredNorm() > 0.0)
        add_branch(f[k], p.x[list.partner(k)], p.x[i], motion, t);
  dem.wall_contacts().for_each([&](const dem::WallContactRecord& c) {
    add_branch(c.force, c.point, p.x[c.particle], motion, t);
  });
  ++samples_;
}

void CoarseGrainedStress::sum_over_ranks(const dem::DemSystem& dem)
{
  if (!dem.distributed())
    return;
  std::vector<double> values;
  values.reserve(9 * sum_.size());
  for (const dem::Mat3& s : sum_)
    values.insert(values.end(), s.data(), s.data() + 9);
  dem.sum_over_ranks(values);
  for (std::size_t k = 0; k < sum_.size(); ++k)
    sum_[k] = Eigen::Map<const dem::Mat3>(values.data() + 9 * k);
}

void CoarseGrainedStress::merge(const CoarseGrainedStress& other)
{
  if (other.sum_.size() != sum_.size())
    throw std::invalid_argument("CoarseGrainedStress::merge: other probes or bins");
  for (std::size_t k = 0; k < sum_.size(); ++k)
    sum_[k] += other.sum_[k];
  samples_ += other.samples_;
}

dem::Mat3 CoarseGrainedStress::mean(std::size_t p, std::size_t b, int span) const
{
  if (b >= bins_ || span < 0 || span >= spans_)
    throw std::out_of_range("CoarseGrainedStress: no such bin or span");
  const std::size_t k =
      (p * static_cast<std::size_t>(spans_) + static_cast<std::size_t>(span)) * bins_ + b;
  return samples_ == 0 ? dem::Mat3::Zero() : dem::Mat3(sum_.at(k) / samples_);
}

dem::Mat3 CoarseGrainedStress::mean(std::size_t p, std::size_t b) const
{
  dem::Mat3 sum = dem::Mat3::Zero();
  for (int span = 0; span < spans_; ++span)
    sum += mean(p, b, span);
  return sum / spans_;
}

double CoarseGrainedStress::lateral_ratio(std::size_t p, std::size_t b, int span) const
{
  return lateral_to_vertical(mean(p, b, span));
}

double CoarseGrainedStress::lateral_ratio(std::size_t p, std::size_t b) const
{
  return lateral_to_vertical(mean(p, b));
}

} // namespace beltsim::coupling
