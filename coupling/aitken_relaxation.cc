#include "coupling/aitken_relaxation.h"

#include <algorithm>
#include <stdexcept>

namespace beltsim::coupling {

AitkenRelaxation::AitkenRelaxation(double initial, double min_factor, double max_factor)
    : omega_(initial), min_(min_factor), max_(max_factor)
{
  if (!(initial > 0.0) || !(min_factor > 0.0) || !(max_factor >= min_factor))
    throw std::invalid_argument("AitkenRelaxation: factors must be positive and ordered");
}

std::vector<double> AitkenRelaxation::step(const std::vector<double>& x,
                                           const std::vector<double>& r)
{
  if (x.size() != r.size())
    throw std::invalid_argument("AitkenRelaxation: x and r differ in size");
  if (last_r_.size() == r.size()) {
    double num = 0.0, den = 0.0;
    for (std::size_t k = 0; k < r.size(); ++k) {
      const double d = r[k] - last_r_[k];
      num += last_r_[k] * d;
      den += d * d;
    }
    if (den > 0.0)
      omega_ = std::clamp(-omega_ * num / den, min_, max_);
  }
  last_r_ = r;
  std::vector<double> next(x.size());
  for (std::size_t k = 0; k < x.size(); ++k)
    next[k] = x[k] + omega_ * r[k];
  return next;
}

} // namespace beltsim::coupling
