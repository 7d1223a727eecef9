#include "app/parameters/shear_parameters.h"

#include "app/case_parameters.h"
#include "app/input_error.h"

#include <algorithm>
#include <deal.II/base/utilities.h>
#include <string>

namespace beltsim::app {

void ShearParameters::declare(dealii::ParameterHandler& prm)
{
  using dealii::Patterns::Double;
  prm.enter_subsection("shear");
  declare_quantity(prm, "cell length", "0.1", Double(1e-3, 10), "m",
                   "Periodic length of the cell along the shear direction (at least 5 particle "
                   "diameters).");
  declare_quantity(prm, "cell width", "0.06", Double(1e-3, 10), "m",
                   "Distance between the smooth side walls (at least 5 particle diameters).");
  declare_quantity(prm, "fill height", "0.12", Double(1e-3, 10), "m",
                   "Height of the loose lattice fill; consolidated, the layer is about half as "
                   "high.");
  declare_quantity(prm, "normal stresses", "2000, 4000, 8000",
                   dealii::Patterns::List(Double(1, 1e8), 1), "Pa",
                   "Normal stress held on the top plate, one test each (comma-separated).");
  declare_quantity(prm, "shear speed", "0.005", Double(1e-6, 10), "m/s",
                   "Speed of the top plate; keep the reported inertial number below 1e-3 for a "
                   "quasi-static result.");
  declare_quantity(prm, "shear distance", "0.03", Double(1e-4, 10), "m",
                   "Travel of the top plate; its second half is averaged.");
  declare_quantity(prm, "consolidation time", "0.3", Double(1e-3, 100), "s",
                   "Under the normal stress before the shear starts.");
  prm.leave_subsection();
}

void ShearParameters::parse(dealii::ParameterHandler& prm)
{
  prm.enter_subsection("shear");
  test.length = prm.get_double("cell length");
  test.width = prm.get_double("cell width");
  test.height = prm.get_double("fill height");
  normal_stresses = dealii::Utilities::string_to_double(
      dealii::Utilities::split_string_list(prm.get("normal stresses")));
  test.shear_speed = prm.get_double("shear speed");
  test.shear_distance = prm.get_double("shear distance");
  test.consolidation_time = prm.get_double("consolidation time");
  prm.leave_subsection();
}

void ShearParameters::check_cell_size(double max_diameter) const
{
  if (std::min({test.length, test.width, test.height}) < 5 * max_diameter)
    throw InputError("shear/cell length, shear/cell width and shear/fill height must each be at "
                     "least 5 particle diameters (" +
                     std::to_string(5 * max_diameter) + " m)");
}

} // namespace beltsim::app
