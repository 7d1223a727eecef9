#include "app/parameters/fill_parameters.h"

#include "app/case_parameters.h"
#include "app/input_error.h"

#include <algorithm>
#include <limits>

namespace beltsim::app {
namespace {

// The dump's particles in the trough's frame: axes names the dump axis of x, y and z.
std::vector<dem::DumpParticle> read_dump(const std::string& path, const std::string& axes)
{
  if (path.empty())
    throw InputError("fill/dump file: '' is not a file; method = dump needs a LIGGGHTS/LAMMPS "
                     "text dump");
  dem::ParticleDump d;
  try {
    d = dem::read_lammps_dump(path);
  } catch (const dem::DumpError& e) {
    throw InputError("fill/dump file: " + std::string(e.what()));
  }
  if (d.particles.empty())
    throw InputError("fill/dump file: '" + path + "' holds no particles (need at least 1)");
  const int from[3] = {axes[0] - 'x', axes[2] - 'x', axes[4] - 'x'};
  for (auto& q : d.particles) {
    const dem::Vec3 x = q.x, v = q.v;
    for (int k = 0; k < 3; ++k) {
      q.x[k] = x[from[k]];
      q.v[k] = v[from[k]];
    }
  }
  return d.particles;
}

} // namespace

void FillParameters::declare(dealii::ParameterHandler& prm)
{
  using dealii::Patterns::Double;
  prm.enter_subsection("fill");
  prm.declare_entry("method", "pour", dealii::Patterns::Selection("pour|lattice|dump"),
                    "pour: random non-overlapping positions up to the pour height, raining into "
                    "the trough (the paper's poured fill; LIGGGHTS insert/pack); lattice: a "
                    "jittered cubic lattice below overfill x the target surface; dump: the "
                    "particles of a LIGGGHTS/LAMMPS text dump (dump file), with their velocities.");
  prm.declare_entry("dump file", "", dealii::Patterns::Anything(),
                    "dump: a text `dump custom` or `write_dump ... custom` file in SI units with "
                    "the columns id type x y z radius (vx vy vz optional, any order); its last "
                    "snapshot is read.  The type is ignored: all take the case's material.");
  prm.declare_entry("dump axes", "x y z",
                    dealii::Patterns::Selection("x y z|x z y|y x z|y z x|z x y|z y x"),
                    "dump: the dump's axes that become the trough's x (along), y (across) and z "
                    "(up); make_rig.py's LIGGGHTS rig has x across and y along: y x z.");
  declare_quantity(prm, "pour height", "0.25", Double(0.01, 10), "m",
                   "pour: particles are generated between the base and this height.");
  declare_quantity(prm, "pour solid fraction", "0.4", Double(0.01, 0.6), "-",
                   "pour: solid fraction aimed at (random insertion jams near 0.38).");
  declare_quantity(prm, "overfill", "1.5", Double(1, 5), "-",
                   "lattice: particles are generated below this multiple of the target surface "
                   "height.");
  declare_quantity(prm, "settle time", "0.5", Double(0, 100), "s",
                   "Settling after generation, sides at the mean angle.");
  declare_quantity(prm, "resettle time", "0.3", Double(0, 100), "s",
                   "Settling after the surface has been shaped.");
  prm.leave_subsection();
}

trough::FillSettings FillParameters::parse(dealii::ParameterHandler& prm)
{
  trough::FillSettings fill;
  prm.enter_subsection("fill");
  const std::string method = prm.get("method");
  fill.method = method == "pour"      ? trough::FillMethod::pour
                : method == "lattice" ? trough::FillMethod::lattice
                                      : trough::FillMethod::given;
  if (fill.method == trough::FillMethod::given)
    fill.given = read_dump(prm.get("dump file"), prm.get("dump axes"));
  fill.pour_height = prm.get_double("pour height");
  fill.pour_fraction = prm.get_double("pour solid fraction");
  fill.overfill = prm.get_double("overfill");
  fill.settle_time = prm.get_double("settle time");
  fill.resettle_time = prm.get_double("resettle time");
  prm.leave_subsection();
  return fill;
}

double FillParameters::smallest_diameter(const trough::FillSettings& fill, double distribution_min)
{
  if (fill.method != trough::FillMethod::given)
    return distribution_min;
  double d = std::numeric_limits<double>::infinity();
  for (const auto& q : fill.given)
    d = std::min(d, 2.0 * q.radius);
  return d;
}

} // namespace beltsim::app
