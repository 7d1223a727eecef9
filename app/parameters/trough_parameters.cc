#include "app/parameters/trough_parameters.h"

#include "app/case_parameters.h"
#include "app/input_error.h"

#include <stdexcept>

namespace beltsim::app {

// Defaults: the paper's rig, a 600 mm belt on a 35 degree three-roll idler, filled with river
// sand (Table 1).
void TroughParameters::declare(dealii::ParameterHandler& prm)
{
  using dealii::Patterns::Double;
  prm.enter_subsection("trough");
  declare_quantity(prm, "centre width", "0.22", Double(1e-3, 10), "m",
                   "Width of the centre panel between the junctions (the belt's mid-surface; the "
                   "rig's fixed base).");
  declare_quantity(prm, "wing length", "0.19", Double(1e-3, 10), "m",
                   "Length of each wing from its junction (the belt's mid-surface; the rig's "
                   "pivoting sides).  The wedge's slip plane must meet the free surface within "
                   "half the belt width, centre width / 2 + wing length, of the junction.");
  declare_quantity(prm, "wing angle", "35", Double(0, 90), "deg",
                   "Inclination of the wings (side rolls) to the horizontal, beta; the rig's mean "
                   "side angle.  0 gives a flat belt (belt only).");
  declare_quantity(prm, "loaded wing length", "0.13", Double(1e-3, 10), "m",
                   "Length of the wing covered by material, from the junction to the material "
                   "edge, L; at most the wing length.");
  declare_quantity(prm, "surcharge angle", "15", Double(0, 80), "deg",
                   "Angle of the fill's free surface to the horizontal, lambda (Table 1 of the "
                   "reference paper gives it per material).");
  prm.leave_subsection();
}

void TroughParameters::parse(dealii::ParameterHandler& prm)
{
  prm.enter_subsection("trough");
  centre_width = prm.get_double("centre width");
  wing_length = prm.get_double("wing length");
  wing_angle = get_angle(prm, "wing angle");
  loaded_wing_length = prm.get_double("loaded wing length");
  surcharge_angle = get_angle(prm, "surcharge angle");
  prm.leave_subsection();
  try {
    validate();
  } catch (const std::invalid_argument& error) {
    throw InputError(error.what());
  }
}

} // namespace beltsim::app
