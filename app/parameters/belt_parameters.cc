#include "app/parameters/belt_parameters.h"

#include "app/case_parameters.h"
#include "app/input_error.h"
#include "app/parameters/belt_pressure_field.h"

#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace beltsim::app {
namespace {

// Defaults come from the fem structs, so that the .prm and the code agree.
std::string str(double value)
{
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

} // namespace

void BeltParameters::declare(dealii::ParameterHandler& prm)
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::Selection;
  const fem::BeltSpanParameters d;

  prm.enter_subsection("span");
  declare_quantity(prm, "idler spacing", str(d.trough.length), Double(0.1, 10), "m",
                   "Idler pitch a, the length of the trough the span covers; the span is periodic "
                   "from idler to idler.");
  declare_quantity(prm, "centre roll length", str(d.idlers.centre_roll_length), Double(0, 10), "m",
                   "Contact length of the horizontal centre roll.");
  declare_quantity(prm, "wing roll length", str(d.idlers.wing_roll_length), Double(0, 10), "m",
                   "Contact length of each inclined wing roll, from the underside fold.");
  prm.declare_entry("roll contact", "unilateral", Selection("unilateral|bilateral"),
                    "Unilateral: the belt may lift off a roll (active set). Bilateral: u.n = 0.");
  prm.leave_subsection();

  prm.enter_subsection("belt");
  declare_quantity(prm, "thickness", str(d.material.thickness), Double(1e-4, 0.1), "m",
                   "Belt thickness (EP400/3: 9 mm).");
  declare_quantity(prm, "density", str(d.material.density), Double(0, 1e5), "kg/m^3",
                   "Belt density; 1156 kg/m^3 x 9 mm = 10.4 kg/m^2.");
  declare_quantity(prm, "longitudinal modulus", str(d.material.longitudinal_modulus),
                   Double(1e3, 1e12), "Pa", "Carcass modulus along the belt: 4000 N/mm / 9 mm.");
  declare_quantity(prm, "transverse modulus", str(d.material.transverse_modulus), Double(1e3, 1e12),
                   "Pa",
                   "Modulus across the belt and through the thickness "
                   "(calibration parameter).");
  declare_quantity(prm, "shear modulus", str(d.material.shear_modulus), Double(1e3, 1e12), "Pa",
                   "Shear modulus, all planes.");
  declare_quantity(prm, "poisson ratio", str(d.material.poisson_ratio), Double(0, 0.49), "-",
                   "nu_12 = nu_13 = nu_23.");
  declare_quantity(prm, "tension", str(d.operation.tension), Double(0, 1e7), "N",
                   "Belt pre-tension T.");
  declare_quantity(prm, "speed", str(d.operation.speed), Double(0, 20), "m/s",
                   "Belt speed v; the effective tension is T - m' v^2.");
  prm.leave_subsection();

  prm.enter_subsection("load");
  declare_quantity(prm, "line load", "0", Double(0, 1e6), "N/m",
                   "Uniform material load on top of the self-weight, as a vertical traction "
                   "on the top face.");
  declare_quantity(prm, "wing pressure", "0", Double(0, 1e7), "Pa",
                   "Uniform normal pressure on both wings, e.g. the Krause-Hettler active "
                   "pressure of `beltsim theory`.");
  prm.declare_entry("pressure field file", "", dealii::Patterns::Anything(),
                    "HDF5 pressure table on the top face (layout in docs/fem.md), a path "
                    "relative to the working directory; replaces line load and wing pressure, "
                    "which must then be 0.  Empty: none.");
  prm.leave_subsection();

  prm.enter_subsection("mesh");
  prm.declare_entry("elements along", std::to_string(d.mesh.n_along), Integer(1, 1000),
                    "Elements along the span.");
  prm.declare_entry("elements centre", std::to_string(d.mesh.n_centre), Integer(1, 1000),
                    "Elements across the centre panel.");
  prm.declare_entry("elements wing", std::to_string(d.mesh.n_wing), Integer(1, 1000),
                    "Elements across each wing panel.");
  declare_quantity(prm, "surface spacing", str(d.surface.spacing), Double(1e-4, 1), "m",
                   "Vertex spacing of the BeltSurface triangle mesh (independent of the FE "
                   "mesh).");
  prm.leave_subsection();
}

void BeltParameters::parse(dealii::ParameterHandler& prm, const fem::TroughSection& trough)
{
  fem::BeltSpanParameters& p = span;
  p.trough = trough;
  if (!(p.trough.wing_angle < 0.5 * std::numbers::pi))
    throw InputError("trough/wing angle: " + str(p.trough.wing_angle * 180 / std::numbers::pi) +
                     " deg, the belt allows [0, 90) deg");
  prm.enter_subsection("span");
  p.trough.length = prm.get_double("idler spacing");
  p.idlers.centre_roll_length = prm.get_double("centre roll length");
  p.idlers.wing_roll_length = prm.get_double("wing roll length");
  p.contact = prm.get("roll contact") == "bilateral" ? fem::ContactModel::bilateral
                                                     : fem::ContactModel::unilateral;
  prm.leave_subsection();

  prm.enter_subsection("belt");
  p.material.thickness = prm.get_double("thickness");
  p.material.density = prm.get_double("density");
  p.material.longitudinal_modulus = prm.get_double("longitudinal modulus");
  p.material.transverse_modulus = prm.get_double("transverse modulus");
  p.material.shear_modulus = prm.get_double("shear modulus");
  p.material.poisson_ratio = prm.get_double("poisson ratio");
  p.operation.tension = prm.get_double("tension");
  p.operation.speed = prm.get_double("speed");
  prm.leave_subsection();

  prm.enter_subsection("load");
  p.load.line_load = prm.get_double("line load");
  p.load.wing_pressure = prm.get_double("wing pressure");
  pressure_field_file = prm.get("pressure field file");
  prm.leave_subsection();

  prm.enter_subsection("mesh");
  p.mesh.n_along = prm.get_integer("elements along");
  p.mesh.n_centre = prm.get_integer("elements centre");
  p.mesh.n_wing = prm.get_integer("elements wing");
  p.surface.spacing = prm.get_double("surface spacing");
  prm.leave_subsection();

  // Checks the fem core would only make at run time.
  const double mass_per_length = p.material.density * p.material.thickness * p.trough.belt_width();
  if (p.operation.tension <= mass_per_length * p.operation.speed * p.operation.speed)
    throw InputError("belt/tension: T = " + str(p.operation.tension) + " N must exceed m' v^2 = " +
                     str(mass_per_length * p.operation.speed * p.operation.speed) +
                     " N (the belt would run slack)");
  pressure_field.reset();
  if (!pressure_field_file.empty()) {
    if (p.load.line_load != 0 || p.load.wing_pressure != 0)
      throw InputError(std::string(pressure_field_parameter) +
                       ": the field is the material load; set load/line load and load/wing "
                       "pressure to 0");
    pressure_field = read_pressure_field(pressure_field_file);
    const double h = p.material.thickness;
    const double half_width =
        fem::TroughCrossSection(p.trough, h).point(p.trough.belt_width() / 2, h / 2).x();
    check_pressure_field_covers(*pressure_field, p.trough.length, half_width);
  }
  try {
    fem::orthotropic_stiffness(p.material);
  } catch (const std::invalid_argument& error) {
    throw InputError("belt: " + std::string(error.what()));
  }
}

} // namespace beltsim::app
