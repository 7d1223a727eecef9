#include "dem/particles/size_distribution.h"

#include <algorithm>
#include <stdexcept>

namespace beltsim::dem {

namespace {

class Monodisperse final : public SizeDistribution
{
public:
  explicit Monodisperse(double d) : d_(d) {}
  double sample(std::mt19937_64&) const override { return d_; }
  double max_diameter() const override { return d_; }
  double min_diameter() const override { return d_; }

private:
  double d_;
};

class UniformDiameter final : public SizeDistribution
{
public:
  UniformDiameter(double lo, double hi) : lo_(lo), hi_(hi)
  {
    if (!(lo > 0.0 && hi >= lo))
      throw std::invalid_argument("uniform diameter: need 0 < d_min <= d_max");
  }
  double sample(std::mt19937_64& rng) const override
  {
    return std::uniform_real_distribution<double>(lo_, hi_)(rng);
  }
  double max_diameter() const override { return hi_; }
  double min_diameter() const override { return lo_; }

private:
  double lo_, hi_;
};

class TableDistribution final : public SizeDistribution
{
public:
  TableDistribution(std::vector<double> d, std::vector<double> c)
      : d_(std::move(d)), c_(std::move(c))
  {
    if (d_.size() < 2 || d_.size() != c_.size() || !std::is_sorted(d_.begin(), d_.end()) ||
        !std::is_sorted(c_.begin(), c_.end()) || c_.back() != 1.0 || d_.front() <= 0.0)
      throw std::invalid_argument(
          "size table: need >= 2 ascending diameters and cumulative fractions ending at 1");
  }
  double sample(std::mt19937_64& rng) const override
  {
    // Inverse transform sampling of the piecewise linear cumulative distribution.
    const double u = std::uniform_real_distribution<double>(c_.front(), 1.0)(rng);
    const auto k = static_cast<std::size_t>(
        std::max<std::ptrdiff_t>(1, std::lower_bound(c_.begin(), c_.end(), u) - c_.begin()));
    const double span = c_[k] - c_[k - 1];
    const double w = span > 0.0 ? (u - c_[k - 1]) / span : 1.0;
    return d_[k - 1] + w * (d_[k] - d_[k - 1]);
  }
  double max_diameter() const override { return d_.back(); }
  double min_diameter() const override { return d_.front(); }

private:
  std::vector<double> d_, c_;
};

} // namespace

std::unique_ptr<SizeDistribution> make_size_distribution(const SizeDistributionSettings& s)
{
  switch (s.kind) {
  case SizeDistributionKind::monodisperse:
    return std::make_unique<Monodisperse>(s.diameter);
  case SizeDistributionKind::uniform_diameter:
    return std::make_unique<UniformDiameter>(s.d_min, s.d_max);
  case SizeDistributionKind::table:
    return std::make_unique<TableDistribution>(s.table_diameter, s.table_cumulative);
  default:
    throw std::invalid_argument("unknown size distribution");
  }
}

} // namespace beltsim::dem
