#include "app/parameters/calibration_parameters.h"

#include "app/case_parameters.h"
#include "app/input_error.h"

#include <deal.II/base/utilities.h>
#include <string>
#include <utility>

namespace beltsim::app {

void CalibrationParameters::declare(dealii::ParameterHandler& prm)
{
  using dealii::Patterns::Double;
  prm.enter_subsection("calibration");
  prm.declare_entry("targets", "repose",
                    dealii::Patterns::Selection("repose|repose and internal friction"),
                    "repose: the angle of repose alone, by adjusting `parameter`.  repose and "
                    "internal friction: also the internal friction angle of the shear cell "
                    "(subsection shear) against material/internal friction angle, by adjusting "
                    "particle and rolling friction together.");
  prm.declare_entry("parameter", "rolling friction",
                    dealii::Patterns::Selection("rolling friction|particle friction"),
                    "The material entry that calibration adjusts.");
  declare_quantity(prm, "lower bound", "0.02", Double(0, 10), "-",
                   "Smallest value of the adjusted parameter.");
  declare_quantity(prm, "upper bound", "1.0", Double(0, 10), "-",
                   "Largest value of the adjusted parameter.");
  const auto range = dealii::Patterns::List(Double(0, 10), 2, 2);
  declare_quantity(prm, "particle friction range", "0.2, 1.2", range, "-",
                   "Lower and upper bound of the particle friction (targets = repose and "
                   "internal friction).");
  declare_quantity(prm, "rolling friction range", "0.02, 1.0", range, "-",
                   "Lower and upper bound of the rolling friction (targets = repose and "
                   "internal friction).");
  declare_quantity(prm, "internal friction tolerance", "2", Double(0.1, 20), "deg",
                   "Half width of the band around material/internal friction angle that a trial "
                   "must reach (targets = repose and internal friction).  One packing of the "
                   "shipped 10 mm cell scatters by 5 deg (standard deviation over seeds, "
                   "docs/calibration.md), so a trial inside the band should be repeated over "
                   "seeds before its angle is claimed.");
  declare_quantity(prm, "max trials", "6", dealii::Patterns::Integer(1, 50), "-",
                   "Tests at most (each: one lifted cylinder, and with the internal friction "
                   "target one shear cell per normal stress).");
  declare_quantity(prm, "cylinder diameter", "0.12", Double(1e-3, 10), "m",
                   "Inner diameter of the lifted cylinder (at least 6 particle diameters).");
  declare_quantity(prm, "fill height", "0.15", Double(1e-3, 10), "m",
                   "Height of the loose fill in the cylinder.");
  declare_quantity(prm, "lift speed", "0.05", Double(1e-4, 10), "m/s",
                   "Speed at which the cylinder is lifted.");
  declare_quantity(prm, "settle time", "0.3", Double(0, 100), "s",
                   "Settling of the fill before the lift.");
  declare_quantity(prm, "max rest time", "1.5", Double(0, 100), "s",
                   "Longest wait after the lift for the heap to come to rest.");
  declare_quantity(prm, "rest velocity", "0.005", Double(0, 10), "m/s",
                   "The heap is at rest once its rms particle velocity falls below this.");
  prm.declare_entry("output material file", "", dealii::Patterns::Anything(),
                    "Where to write the calibrated material file; empty: "
                    "material_calibrated.prm in the run folder.");
  prm.leave_subsection();
}

void CalibrationParameters::parse(dealii::ParameterHandler& prm)
{
  prm.enter_subsection("calibration");
  internal_friction_target = prm.get("targets") == "repose and internal friction";
  parameter = prm.get("parameter");
  lower_bound = prm.get_double("lower bound");
  upper_bound = prm.get_double("upper bound");
  if (!(upper_bound > lower_bound))
    throw InputError("calibration/upper bound must exceed calibration/lower bound");
  for (const auto& [k, name] :
       {std::pair{0, "particle friction range"}, {1, "rolling friction range"}}) {
    const auto bounds =
        dealii::Utilities::string_to_double(dealii::Utilities::split_string_list(prm.get(name)));
    if (!(bounds[1] > bounds[0]))
      throw InputError(std::string("calibration/") + name + " = " + prm.get(name) +
                       ": the upper bound must exceed the lower one");
    friction_box.lower[k] = bounds[0];
    friction_box.upper[k] = bounds[1];
  }
  internal_friction_tolerance = get_angle(prm, "internal friction tolerance");
  max_trials = prm.get_integer("max trials");
  test.cylinder_diameter = prm.get_double("cylinder diameter");
  test.fill_height = prm.get_double("fill height");
  test.lift_speed = prm.get_double("lift speed");
  test.settle_time = prm.get_double("settle time");
  test.max_rest_time = prm.get_double("max rest time");
  test.rest_velocity = prm.get_double("rest velocity");
  output_material_file = prm.get("output material file");
  prm.leave_subsection();
}

} // namespace beltsim::app
