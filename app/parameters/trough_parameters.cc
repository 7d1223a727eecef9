#include "app/parameters/trough_parameters.h"

#include "app/case_parameters.h"

namespace beltsim::app {

void TroughParameters::declare(dealii::ParameterHandler& prm)
{
  using dealii::Patterns::Double;
  prm.enter_subsection("trough");
  declare_quantity(prm, "wing angle", "35", Double(1, 90), "deg",
                   "Inclination of the wing (side roll) to the horizontal, beta.");
  declare_quantity(prm, "loaded wing length", "0.13", Double(1e-3, 10), "m",
                   "Length of the wing covered by material, from the idler junction to the "
                   "material edge, L.");
  declare_quantity(prm, "half width", "0.3", Double(1e-3, 10), "m",
                   "The critical slip plane must meet the free surface within this horizontal "
                   "distance of the idler junction (half of a 600 mm belt by default).");
  prm.leave_subsection();
}

void TroughParameters::parse(dealii::ParameterHandler& prm)
{
  prm.enter_subsection("trough");
  wing_angle = get_angle(prm, "wing angle");
  loaded_wing_length = prm.get_double("loaded wing length");
  half_width = prm.get_double("half width");
  prm.leave_subsection();
}

} // namespace beltsim::app
