#include "app/parameters/fill_parameters.h"

#include "app/case_parameters.h"

namespace beltsim::app {

void FillParameters::declare(dealii::ParameterHandler& prm)
{
  using dealii::Patterns::Double;
  prm.enter_subsection("fill");
  prm.declare_entry("method", "pour", dealii::Patterns::Selection("pour|lattice"),
                    "pour: random non-overlapping positions up to the pour height, raining into "
                    "the trough (the paper's poured fill; LIGGGHTS insert/pack); lattice: a "
                    "jittered cubic lattice below overfill x the target surface.");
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
  fill.method =
      prm.get("method") == "pour" ? trough::FillMethod::pour : trough::FillMethod::lattice;
  fill.pour_height = prm.get_double("pour height");
  fill.pour_fraction = prm.get_double("pour solid fraction");
  fill.overfill = prm.get_double("overfill");
  fill.settle_time = prm.get_double("settle time");
  fill.resettle_time = prm.get_double("resettle time");
  prm.leave_subsection();
  return fill;
}

} // namespace beltsim::app
