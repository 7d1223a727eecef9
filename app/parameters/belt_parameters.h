#pragma once
// Subsections `span`, `belt`, `load` and `mesh`: one idler span of the FE belt
// (fem/belt_span.h).  Parsed into the plain struct the fem core takes.

#include "fem/belt_span.h"

#include <deal.II/base/parameter_handler.h>

namespace beltsim::app {

struct BeltParameters
{
  fem::BeltSpanParameters span;

  static void declare(dealii::ParameterHandler& prm);
  void parse(dealii::ParameterHandler& prm);
};

} // namespace beltsim::app
