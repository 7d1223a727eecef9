#include "app/parameters/pad_parameters.h"

#include "app/case_parameters.h"

namespace beltsim::app {

void PadParameters::declare(dealii::ParameterHandler& prm)
{
  prm.enter_subsection("pads");
  declare_quantity(prm, "length", "0.055", dealii::Patterns::Double(1e-3, 1), "m",
                   "Edge length of a square pressure pad.");
  prm.leave_subsection();
}

void PadParameters::parse(dealii::ParameterHandler& prm)
{
  prm.enter_subsection("pads");
  length = prm.get_double("length");
  prm.leave_subsection();
}

} // namespace beltsim::app
