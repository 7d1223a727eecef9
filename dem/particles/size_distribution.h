#pragma once

#include <memory>
#include <random>
#include <vector>

namespace beltsim::dem {

enum class SizeDistributionKind
{
  monodisperse,
  uniform_diameter, // diameter uniform over [d_min, d_max], e.g. the paper's 2-5 mm sand
  table             // user table of (diameter, cumulative fraction by number)
};

struct SizeDistributionSettings
{
  SizeDistributionKind kind = SizeDistributionKind::monodisperse;
  double diameter = 0.005;
  double d_min = 0.002;
  double d_max = 0.005;
  // For `table`: diameters ascending with the cumulative number fraction at each, the last 1.
  // Between rows the diameter is interpolated linearly in the cumulative fraction.
  std::vector<double> table_diameter;
  std::vector<double> table_cumulative;
};

// Draws particle diameters.
class SizeDistribution
{
public:
  virtual ~SizeDistribution() = default;
  virtual double sample(std::mt19937_64& rng) const = 0;
  virtual double max_diameter() const = 0;
  virtual double min_diameter() const = 0;
};

std::unique_ptr<SizeDistribution> make_size_distribution(const SizeDistributionSettings& s);

} // namespace beltsim::dem
