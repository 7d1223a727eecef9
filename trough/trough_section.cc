#include "trough/trough_section.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace beltsim::trough {
namespace {

void require(bool ok, const std::string& message)
{
  if (!ok)
    throw std::invalid_argument(message);
}

} // namespace

const char* to_string(Panel p)
{
  switch (p) {
  case Panel::left_wing:
    return "left";
  case Panel::centre:
    return "centre";
  case Panel::right_wing:
    return "right";
  }
  throw std::logic_error("unknown panel");
}

double side_sign(Panel p)
{
  return p == Panel::left_wing ? -1.0 : p == Panel::right_wing ? 1.0 : 0.0;
}

int wing_index(Panel wing)
{
  if (wing == Panel::centre)
    throw std::logic_error("wing_index: the centre panel is no wing");
  return wing == Panel::left_wing ? 0 : 1;
}

void TroughSection::validate() const
{
  const auto metres = [](double value) {
    std::ostringstream s;
    s << value << " m";
    return s.str();
  };
  require(centre_width > 0.0,
          "trough/centre width = " + metres(centre_width) + " must be positive");
  require(wing_length > 0.0, "trough/wing length = " + metres(wing_length) + " must be positive");
  require(loaded_wing_length > 0.0 && loaded_wing_length <= wing_length,
          "trough/loaded wing length = " + metres(loaded_wing_length) +
              " must lie in (0, trough/wing length = " + metres(wing_length) + "]");
  require(surcharge_angle >= 0.0, "trough/surcharge angle must not be negative");
}

double TroughSection::top_half_width() const
{
  return 0.5 * centre_width + wing_length * std::cos(wing_angle);
}

Eigen::Vector2d TroughSection::junction(Panel wing) const
{
  return {side_sign(wing) * 0.5 * centre_width, 0.0};
}

Eigen::Vector2d TroughSection::up_wing(Panel wing, double beta)
{
  return {side_sign(wing) * std::cos(beta), std::sin(beta)};
}

Eigen::Vector2d TroughSection::inward_normal(Panel wing, double beta)
{
  return {-side_sign(wing) * std::sin(beta), std::cos(beta)};
}

Eigen::Vector2d TroughSection::point_on_wing(Panel wing, double along) const
{
  return junction(wing) + along * up_wing(wing, wing_angle);
}

double TroughSection::fill_surface_height(double y) const
{
  // Edge at (y_e, z_e) = (b/2 + L cos β, L sin β); z = z_e + (y_e - |y|) tan λ.
  const double y_edge = 0.5 * centre_width + loaded_wing_length * std::cos(wing_angle);
  const double z_edge = loaded_wing_length * std::sin(wing_angle);
  return z_edge + (y_edge - std::abs(y)) * std::tan(surcharge_angle);
}

bool TroughSection::inside(double y, double z, double r) const
{
  if (z < r)
    return false;
  if (std::abs(y) > top_half_width())
    return false;
  for (Panel wing : both_wings) {
    const Eigen::Vector2d p(y, z);
    if ((p - junction(wing)).dot(inward_normal(wing, wing_angle)) < r)
      return false;
  }
  return true;
}

double TroughSection::fill_area() const
{
  const double y_edge = 0.5 * centre_width + loaded_wing_length * std::cos(wing_angle);
  const double z_edge = loaded_wing_length * std::sin(wing_angle);
  const double below_edges = 0.5 * (centre_width + 2.0 * y_edge) * z_edge;
  const double surcharge = y_edge * y_edge * std::tan(surcharge_angle); // two triangles
  return below_edges + surcharge;
}

} // namespace beltsim::trough
