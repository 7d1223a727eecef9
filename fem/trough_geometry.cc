#include "fem/trough_geometry.h"

#include <cmath>
#include <stdexcept>

namespace beltsim::fem {

TroughCrossSection::TroughCrossSection(const TroughSection& shape, double thickness)
    : shape_(shape), thickness_(thickness)
{
  if (shape.centre_width <= 0 || shape.wing_length <= 0 || thickness <= 0)
    throw std::invalid_argument("TroughCrossSection: widths and thickness must be positive");
  if (shape.wing_angle < 0 || shape.wing_angle >= M_PI / 2)
    throw std::invalid_argument("TroughCrossSection: wing angle must be in [0, 90) degrees");
}

Panel TroughCrossSection::panel(double s) const
{
  // Tolerance so that mesh vertices placed on a fold by summing step sizes are
  // recognised as fold points.
  const double tol = 1e-12 * shape_.belt_width();
  if (s > fold_s() + tol)
    return Panel::right_wing;
  if (s < -fold_s() - tol)
    return Panel::left_wing;
  return Panel::centre;
}

Eigen::Vector2d TroughCrossSection::tangent(Panel panel) const
{
  if (panel == Panel::centre)
    return {1, 0};
  // s grows towards +y: up the right wing, down the left one.
  return trough::side_sign(panel) * TroughSection::up_wing(panel, shape_.wing_angle);
}

Eigen::Vector2d TroughCrossSection::normal(Panel panel) const
{
  const Eigen::Vector2d t = tangent(panel);
  return {-t.y(), t.x()};
}

Eigen::Vector2d TroughCrossSection::point(double s, double t) const
{
  const double tol = 1e-12 * shape_.belt_width();
  const Panel p = panel(s);
  const double side = s >= 0 ? 1.0 : -1.0;
  const Eigen::Vector2d fold(side * fold_s(), 0.0);
  if (p == Panel::centre && std::abs(std::abs(s) - fold_s()) <= tol) {
    // Mitre vector m with m.n_centre = m.n_wing = 1: m = (n1 + n2) / (1 + n1.n2).
    const Eigen::Vector2d n1 = normal(Panel::centre);
    const Eigen::Vector2d n2 = normal(side > 0 ? Panel::right_wing : Panel::left_wing);
    return fold + t * (n1 + n2) / (1 + n1.dot(n2));
  }
  if (p == Panel::centre)
    return Eigen::Vector2d(s, 0.0) + t * normal(p);
  return fold + (s - fold.x()) * tangent(p) + t * normal(p);
}

double TroughCrossSection::top_width() const
{
  const double h = thickness_ / 2;
  return (point(fold_s(), h) - point(-fold_s(), h)).norm() +
         2 * (point(edge_s(), h) - point(fold_s(), h)).norm();
}

} // namespace beltsim::fem
