#include "app/parameters/calibration_parameters.h"

#include "app/case_parameters.h"
#include "app/input_error.h"

namespace beltsim::app {

void CalibrationParameters::declare(dealii::ParameterHandler& prm)
{
  using dealii::Patterns::Double;
  prm.enter_subsection("calibration");
  prm.declare_entry("parameter", "rolling friction",
                    dealii::Patterns::Selection("rolling friction|particle friction"),
                    "The material entry that calibration adjusts.");
  declare_quantity(prm, "lower bound", "0.02", Double(0, 10), "-",
                   "Smallest value of the adjusted parameter.");
  declare_quantity(prm, "upper bound", "1.0", Double(0, 10), "-",
                   "Largest value of the adjusted parameter.");
  declare_quantity(prm, "max trials", "6", dealii::Patterns::Integer(1, 50), "-",
                   "Angle-of-repose tests at most.");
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
  parameter = prm.get("parameter");
  lower_bound = prm.get_double("lower bound");
  upper_bound = prm.get_double("upper bound");
  if (!(upper_bound > lower_bound))
    throw InputError("calibration/upper bound must exceed calibration/lower bound");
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
