#include "app/parameters/coupling_parameters.h"

#include "app/case_parameters.h"

namespace beltsim::app {

void CouplingParameters::declare(dealii::ParameterHandler& prm)
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::Selection;
  prm.enter_subsection("span");
  declare_quantity(prm, "spans", "1", Integer(1, 100), "-",
                   "Idler spans in the periodic DEM box (the FE solves one periodic span).");
  declare_quantity(prm, "idler rotating mass", "7", Double(0, 1000), "kg",
                   "Rotating mass of one idler set (three rolls), for DIN 22101's q_RO in the "
                   "main-resistance comparison.");
  prm.leave_subsection();

  prm.enter_subsection("coupling");
  prm.declare_entry("mode", "steady", Selection("steady|staggered|rigid"),
                    "steady: DEM windows of whole transits, FE solve, Aitken relaxation; "
                    "staggered: an FE solve every `stagger steps` DEM steps; rigid: no FE, the "
                    "belt keeps its idler shape (the control).");
  prm.declare_entry("frame", "belt", Selection("belt|lab"),
                    "belt: the material nearly at rest, the sag travels through the belt as a "
                    "wave; lab: the belt shape at rest, its surface runs at the belt speed "
                    "(docs/coupling.md compares their costs).");
  declare_quantity(prm, "window transits", "1", Double(1, 1000), "-",
                   "DEM window of one coupling iteration, in transits a / v of the material "
                   "through the span; at least one.");
  declare_quantity(prm, "relaxation", "0.5", Double(0.01, 1), "-",
                   "First Aitken relaxation factor (steady); the fixed factor (staggered).");
  declare_quantity(prm, "ramp time", "0.05", Double(0, 100), "s",
                   "A new belt shape blends into the DEM over this time, not measured.");
  declare_quantity(prm, "tolerance", "0.02", Double(1e-6, 1), "-",
                   "On the relative changes of belt displacement and belt load per iteration, "
                   "net of the window-to-window noise.");
  declare_quantity(prm, "max iterations", "8", Integer(1, 1000), "-",
                   "Coupling iterations (DEM windows); unconverged after them: exit 1.");
  declare_quantity(prm, "stagger steps", "5000", Integer(1, 100000000), "-",
                   "staggered: DEM steps between FE solves; at least about 0.1 s of simulated "
                   "time, or the bed's inertia drives the belt into oscillation.");
  declare_quantity(prm, "speed ramp time", "0.2", Double(0, 100), "s",
                   "After the fill the belt speed rises from 0 to belt/speed over this time.");
  declare_quantity(prm, "bins along", "20", Integer(2, 10000), "-",
                   "Measuring bins over one idler span (a / n each).");
  declare_quantity(prm, "bin width up wing", "0.01", Double(1e-4, 1), "m",
                   "Pressure bins up each wing from the junction.");
  declare_quantity(prm, "stress kernel width", "0.005", Double(1e-5, 1), "m",
                   "Standard deviation of the Gaussian coarse-graining kernel in the "
                   "cross-section; the K probes sit 3 widths off the wing.");
  declare_quantity(prm, "probe height", "0.5", Double(0, 1), "-",
                   "K probes this fraction of the loaded wing length up each wing.");
  declare_quantity(prm, "stress sample steps", "20", Integer(1, 1000000), "-",
                   "DEM steps between coarse-grained stress samples.");
  prm.leave_subsection();

  prm.enter_subsection("restart");
  prm.declare_entry("file", "", dealii::Patterns::Anything(),
                    "A restart.bin of an earlier span run of the same case to continue from, at "
                    "the iteration it reached; empty: a fresh run.  Every span run writes "
                    "restart.bin after each iteration and when it ends or is interrupted.");
  prm.leave_subsection();
}

void CouplingParameters::parse(dealii::ParameterHandler& prm)
{
  prm.enter_subsection("span");
  spans = prm.get_integer("spans");
  idler_rotating_mass = prm.get_double("idler rotating mass");
  prm.leave_subsection();
  prm.enter_subsection("coupling");
  const std::string mode = prm.get("mode");
  coupling.mode = mode == "steady"      ? coupling::CouplingMode::steady
                  : mode == "staggered" ? coupling::CouplingMode::staggered
                                        : coupling::CouplingMode::rigid;
  coupling.frame = prm.get("frame") == "lab" ? coupling::Frame::lab : coupling::Frame::belt;
  coupling.window_transits = prm.get_double("window transits");
  coupling.relaxation = prm.get_double("relaxation");
  coupling.ramp_time = prm.get_double("ramp time");
  coupling.tolerance = prm.get_double("tolerance");
  coupling.max_iterations = prm.get_integer("max iterations");
  coupling.stagger_steps = prm.get_integer("stagger steps");
  speed_ramp_time = prm.get_double("speed ramp time");
  bins.along = static_cast<std::size_t>(prm.get_integer("bins along"));
  bins.across_width = prm.get_double("bin width up wing");
  stress_width = prm.get_double("stress kernel width");
  probe_height = prm.get_double("probe height");
  stress_sample_steps = prm.get_integer("stress sample steps");
  prm.leave_subsection();
  prm.enter_subsection("restart");
  restart_file = prm.get("file");
  prm.leave_subsection();
}

} // namespace beltsim::app
