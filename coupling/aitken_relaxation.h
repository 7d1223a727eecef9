#pragma once
// Aitken's dynamic relaxation of a fixed-point iteration x <- x + omega r (Irons & Tuck 1969;
// Kuettler & Wall 2008): omega_k = -omega_(k-1) r_(k-1) . (r_k - r_(k-1)) / |r_k - r_(k-1)|^2.
// Chosen over IQN-ILS for the span: the coupled field is one belt shape, the iterations are few
// (3-6) and their residuals carry DEM noise, in which IQN-ILS's least-squares fit of a secant
// model from residual differences is the first thing to go wrong; Aitken needs one dot product
// and its factor is clamped to [min_factor, max_factor] against noise.

#include <utility>
#include <vector>

namespace beltsim::coupling {

class AitkenRelaxation
{
public:
  AitkenRelaxation(double initial, double min_factor = 0.05, double max_factor = 1.0);

  // The next iterate x + omega r, with omega updated from r and the last residual.
  std::vector<double> step(const std::vector<double>& x, const std::vector<double>& r);
  double factor() const { return omega_; }
  // Its memory, for restart files: the factor and the last residual.
  const std::vector<double>& last_residual() const { return last_r_; }
  void restore(double factor, std::vector<double> last_residual)
  {
    omega_ = factor;
    last_r_ = std::move(last_residual);
  }

private:
  double omega_, min_, max_;
  std::vector<double> last_r_;
};

} // namespace beltsim::coupling
