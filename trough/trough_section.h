#pragma once
// The cross-section of a three-roll troughed belt and of the fill it carries, described once for
// the wedge theory, the rig and the FE belt.  Coordinates: y across the belt (y > 0 on the right
// wing), z up, origin on the centre line of the centre panel; x runs along the conveyor.  The
// centre panel lies at z = 0 between the junctions y = ±centre_width/2; each wing rises outwards
// from its junction at the wing angle β.  The fill's free surface is a plane through the material
// edge (loaded_wing_length up each wing) rising at the surcharge angle λ towards the centre line
// (Krause-Hettler's wedge, the paper's Fig. 2).

#include <Eigen/Core>
#include <array>

namespace beltsim::trough {

enum class Panel
{
  left_wing, // y < 0
  centre,
  right_wing // y > 0
};
inline constexpr std::array<Panel, 2> both_wings{{Panel::left_wing, Panel::right_wing}};

// "left", "centre", "right": the names in output keys such as "left bottom".
const char* to_string(Panel p);
// The sign of y on that panel: -1 on the left wing, 0 on the centre, +1 on the right wing.
double side_sign(Panel p);
// 0 for the left wing, 1 for the right: the index into per-wing arrays.
int wing_index(Panel wing);

// Defaults: the paper's rig, a 600 mm belt on a 35° three-roll idler.
struct TroughSection
{
  double centre_width = 0.22;             ///< b [m], between the junctions (mid-surface)
  double wing_length = 0.19;              ///< [m], junction to wing edge (mid-surface)
  double wing_angle = 0.6108652381980153; ///< β [rad] (35°) to the horizontal; 0: a flat belt
  double loaded_wing_length = 0.13;       ///< L [m], junction to the material edge on a wing
  double surcharge_angle = 0.0;           ///< λ [rad], free surface to the horizontal
  double length = 0.065;                  ///< [m] along the conveyor: the rig between its end
                                          ///< walls (or period), the FE belt's idler pitch

  /// Throws std::invalid_argument naming the offending `trough/...` entry and its value.  The
  /// angles' ranges and the length are left to each user: a flat belt has β = 0, a retaining
  /// wall β = 90°.
  void validate() const;

  double belt_width() const { return centre_width + 2 * wing_length; } ///< [m]
  /// Half the belt width [m]: the theory's limit on how far across the wedge may reach.
  double half_width() const { return belt_width() / 2; }
  /// Horizontal distance of the wing edges from the centre line at β [m].
  double top_half_width() const;

  /// Junction (fold) of a wing in the (y, z) plane.
  Eigen::Vector2d junction(Panel wing) const;
  /// Unit vector up a wing from its junction when the wing stands at angle beta.
  static Eigen::Vector2d up_wing(Panel wing, double beta);
  /// Unit normal of a wing at angle beta, pointing into the trough.
  static Eigen::Vector2d inward_normal(Panel wing, double beta);
  /// Point `along` up a wing at β.
  Eigen::Vector2d point_on_wing(Panel wing, double along) const;

  /// Height of the fill's free surface above y [m].
  double fill_surface_height(double y) const;
  /// Cross-section area of the fill [m²]: the trapezoid below the edges plus the surcharge.
  double fill_area() const;
  /// Whether a sphere of radius r centred at (y, z) lies inside the trough at β: above the centre
  /// panel and inside both wings, its centre across no further than the wing edges.
  bool inside(double y, double z, double r) const;
};

} // namespace beltsim::trough
