// Cross-section of the troughed belt in its reference (idler) shape: the
// trough::TroughSection with the belt's thickness, parametrised by arc length
// across the belt.
#pragma once

#include "trough/trough_section.h"

#include <Eigen/Core>

namespace beltsim::fem {

using trough::Panel;
using trough::TroughSection;

// Maps (s, t) to (y, z): s in [-B/2, B/2] is the mid-surface arc length from the
// belt centre line (y > 0 for s > 0), t in [-h/2, h/2] the offset along the
// normal, which points up into the trough.  The fold lines are sharp; offset
// surfaces meet there on the bisector (a mitre), so top and bottom faces are
// exactly plane in each panel and the cross-section area is exactly B h.
class TroughCrossSection
{
public:
  TroughCrossSection(const TroughSection& shape, double thickness);

  Eigen::Vector2d point(double s, double t) const;
  Eigen::Vector2d tangent(Panel panel) const; // d(point)/ds on the mid-surface
  Eigen::Vector2d normal(Panel panel) const;  // tangent turned +90 degrees
  Panel panel(double s) const;                // folds belong to the centre

  double fold_s() const { return shape_.centre_width / 2; }
  double edge_s() const { return shape_.belt_width() / 2; }
  double thickness() const { return thickness_; }
  const TroughSection& shape() const { return shape_; }

  // Length across the top face (t = +h/2); shorter than B by the mitres.
  double top_width() const;

private:
  TroughSection shape_;
  double thickness_;
};

} // namespace beltsim::fem
