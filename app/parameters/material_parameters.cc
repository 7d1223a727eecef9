#include "app/parameters/material_parameters.h"

#include "app/case_parameters.h"
#include "app/input_error.h"

#include <cmath>
#include <sstream>

namespace beltsim::app {
namespace {

// "d1:F1, d2:F2, ..." with diameters in m and cumulative number fractions.
void parse_size_table(const std::string& text, dem::SizeDistributionSettings& s)
{
  std::istringstream rows(text);
  std::string row;
  while (std::getline(rows, row, ',')) {
    const auto colon = row.find(':');
    if (colon == std::string::npos)
      throw InputError("material/size table: expected 'diameter:cumulative fraction' pairs, got '" +
                       row + "'");
    s.table_diameter.push_back(std::stod(row.substr(0, colon)));
    s.table_cumulative.push_back(std::stod(row.substr(colon + 1)));
  }
  const auto n = s.table_diameter.size();
  if (n < 2)
    throw InputError("material/size table: needs at least two rows");
  for (std::size_t i = 1; i < n; ++i)
    if (!(s.table_diameter[i] > s.table_diameter[i - 1]) ||
        !(s.table_cumulative[i] >= s.table_cumulative[i - 1]))
      throw InputError("material/size table: diameters must increase and fractions must not fall");
  if (std::abs(s.table_cumulative.back() - 1.0) > 1e-12 || s.table_diameter.front() <= 0.0)
    throw InputError("material/size table: the last cumulative fraction must be 1 and diameters "
                     "positive");
}

} // namespace

// Defaults: river sand of the reference paper (Tables 1 and 2), 5 mm spheres
// with the contact constants of the LIGGGHTS cross-check (shared/bench).
void MaterialParameters::declare(dealii::ParameterHandler& prm)
{
  using dealii::Patterns::Double;
  prm.enter_subsection("material");
  prm.declare_entry("name", "river sand", dealii::Patterns::Anything(),
                    "Name of the bulk solid, used in reports.");
  declare_quantity(prm, "internal friction angle", "46", Double(1, 89), "deg",
                   "Angle of internal friction of the bulk solid, phi_i.");
  declare_quantity(prm, "dem internal friction angle", "0", Double(0, 89), "deg",
                   "Angle of internal friction of the DEM material (the spheres) as `beltsim "
                   "shear` measures it; 0: not measured. Where it is set, the span also compares "
                   "its wing pressures with the wedge theory at this angle.");
  declare_quantity(prm, "wall friction angle", "26", Double(0, 89), "deg",
                   "Friction angle between bulk solid and belt, phi_w. The DEM particle-belt "
                   "friction coefficient is tan(phi_w).");
  declare_quantity(prm, "bulk density", "1590", Double(1, 25000), "kg/m^3",
                   "Bulk density of the material in the trough.");
  declare_quantity(prm, "solids density", "2590", Double(1, 25000), "kg/m^3",
                   "Density of the particles themselves (pycnometer).");
  prm.declare_entry("size distribution", "monodisperse",
                    dealii::Patterns::Selection("monodisperse|uniform diameter|table"),
                    "Particle sizes: one diameter, diameters uniform over [minimum, maximum], or "
                    "the size table.");
  declare_quantity(prm, "particle diameter", "0.005", Double(1e-5, 1), "m",
                   "Diameter of monodisperse particles.");
  declare_quantity(prm, "minimum diameter", "0.002", Double(1e-5, 1), "m",
                   "Smallest diameter of the uniform distribution.");
  declare_quantity(prm, "maximum diameter", "0.005", Double(1e-5, 1), "m",
                   "Largest diameter of the uniform distribution.");
  declare_quantity(prm, "size table", "0.004:0.5, 0.006:1", dealii::Patterns::Anything(), "m : -",
                   "Table of 'diameter:cumulative number fraction' pairs, ascending.");
  declare_quantity(prm, "youngs modulus", "5e7", Double(1e3, 1e12), "Pa",
                   "Young's modulus of the particles (a reduced DEM value).");
  declare_quantity(prm, "poisson ratio", "0.3", Double(0, 0.499), "-",
                   "Poisson's ratio of the particles.");
  declare_quantity(prm, "restitution", "0.5", Double(0.01, 1), "-",
                   "Coefficient of restitution of every contact of this material.");
  declare_quantity(prm, "particle friction", "0.5", Double(0, 10), "-",
                   "Coulomb friction coefficient between particles.");
  declare_quantity(prm, "rolling friction", "0.3", Double(0, 10), "-",
                   "Rolling resistance coefficient mu_r of every contact of this material.");
  declare_quantity(prm, "rolling damping", "0", Double(0, 10), "-",
                   "Viscous damping ratio of the EPSD rolling spring.");
  declare_quantity(prm, "cohesion energy density", "0", Double(0, 1e9), "J/m^3",
                   "SJKR cohesion between particles and on the belt; 0 switches it off.");
  declare_quantity(prm, "end wall friction", "0.3", Double(0, 10), "-",
                   "Coulomb friction coefficient between particles and the end walls.");
  declare_quantity(prm, "repose angle min", "32", Double(0, 89), "deg",
                   "Lower end of the angle of repose that calibration aims for (Table 2).");
  declare_quantity(prm, "repose angle max", "34", Double(0, 89), "deg",
                   "Upper end of the angle of repose that calibration aims for (Table 2).");
  prm.leave_subsection();
}

void MaterialParameters::parse(dealii::ParameterHandler& prm)
{
  prm.enter_subsection("material");
  name = prm.get("name");
  internal_friction_angle = get_angle(prm, "internal friction angle");
  dem_internal_friction_angle = get_angle(prm, "dem internal friction angle");
  wall_friction_angle = get_angle(prm, "wall friction angle");
  bulk_density = prm.get_double("bulk density");
  solids_density = prm.get_double("solids density");

  size_distribution = {};
  const std::string kind = prm.get("size distribution");
  size_distribution.diameter = prm.get_double("particle diameter");
  size_distribution.d_min = prm.get_double("minimum diameter");
  size_distribution.d_max = prm.get_double("maximum diameter");
  if (kind == "monodisperse") {
    size_distribution.kind = dem::SizeDistributionKind::monodisperse;
  } else if (kind == "uniform diameter") {
    size_distribution.kind = dem::SizeDistributionKind::uniform_diameter;
    if (!(size_distribution.d_max > size_distribution.d_min))
      throw InputError("material/maximum diameter must exceed material/minimum diameter");
  } else {
    size_distribution.kind = dem::SizeDistributionKind::table;
    parse_size_table(prm.get("size table"), size_distribution);
  }
  youngs_modulus = prm.get_double("youngs modulus");
  poisson_ratio = prm.get_double("poisson ratio");
  restitution = prm.get_double("restitution");
  particle_friction = prm.get_double("particle friction");
  rolling_friction = prm.get_double("rolling friction");
  rolling_damping = prm.get_double("rolling damping");
  cohesion_energy_density = prm.get_double("cohesion energy density");
  end_wall_friction = prm.get_double("end wall friction");
  repose_angle_min = get_angle(prm, "repose angle min");
  repose_angle_max = get_angle(prm, "repose angle max");
  if (repose_angle_max < repose_angle_min)
    throw InputError("material/repose angle max must not be below material/repose angle min");
  prm.leave_subsection();
}

dem::Material MaterialParameters::particle_material() const
{
  return {name, youngs_modulus, poisson_ratio, solids_density};
}

dem::PairProperties MaterialParameters::particle_pair() const
{
  dem::PairProperties p;
  p.restitution = restitution;
  p.friction = particle_friction;
  p.rolling_friction = rolling_friction;
  p.rolling_damping = rolling_damping;
  p.cohesion_energy_density = cohesion_energy_density;
  return p;
}

dem::PairProperties MaterialParameters::belt_pair() const
{
  dem::PairProperties p = particle_pair();
  p.friction = std::tan(wall_friction_angle);
  return p;
}

dem::PairProperties MaterialParameters::end_wall_pair() const
{
  dem::PairProperties p = particle_pair();
  p.friction = end_wall_friction;
  p.cohesion_energy_density = 0.0;
  return p;
}

} // namespace beltsim::app
