#include "app/parameters/material_parameters.h"

#include "app/case_parameters.h"

namespace beltsim::app {

// Defaults: river sand of the reference paper (Tables 1 and 2).
void MaterialParameters::declare(dealii::ParameterHandler& prm)
{
  using dealii::Patterns::Double;
  prm.enter_subsection("material");
  prm.declare_entry("name", "river sand", dealii::Patterns::Anything(),
                    "Name of the bulk solid, used in reports.");
  declare_quantity(prm, "internal friction angle", "46", Double(1, 89), "deg",
                   "Angle of internal friction of the bulk solid, phi_i.");
  declare_quantity(prm, "wall friction angle", "26", Double(0, 89), "deg",
                   "Friction angle between bulk solid and belt, phi_w.");
  declare_quantity(prm, "surcharge angle", "15", Double(0, 80), "deg",
                   "Surcharge angle of the free surface, lambda.");
  declare_quantity(prm, "bulk density", "1590", Double(1, 25000), "kg/m^3",
                   "Bulk density of the material in the trough.");
  declare_quantity(prm, "solids density", "2590", Double(1, 25000), "kg/m^3",
                   "Density of the particles themselves (pycnometer).");
  prm.leave_subsection();
}

void MaterialParameters::parse(dealii::ParameterHandler& prm)
{
  prm.enter_subsection("material");
  name = prm.get("name");
  internal_friction_angle = get_angle(prm, "internal friction angle");
  wall_friction_angle = get_angle(prm, "wall friction angle");
  surcharge_angle = get_angle(prm, "surcharge angle");
  bulk_density = prm.get_double("bulk density");
  solids_density = prm.get_double("solids density");
  prm.leave_subsection();
}

} // namespace beltsim::app
