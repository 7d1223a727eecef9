#pragma once
// Subsections `span`, `belt`, `load` and `mesh`: one idler span of the FE belt
// (fem/belt_span.h) over the `trough` cross-section.  Parsed into the plain
// struct the fem core takes.

#include "fem/belt_span.h"
#include "fem/pressure_field.h"

#include <deal.II/base/parameter_handler.h>
#include <optional>
#include <string>

namespace beltsim::app {

struct BeltParameters
{
  fem::BeltSpanParameters span;
  // The material load read from `load/pressure field file`, if one is given:
  // it replaces the line load and the wing pressure.
  std::string pressure_field_file;
  std::optional<fem::PressureField> pressure_field;

  static void declare(dealii::ParameterHandler& prm);
  /// Reads the span over `trough`, whose length becomes `span/idler spacing`.
  void parse(dealii::ParameterHandler& prm, const fem::TroughSection& trough);
};

} // namespace beltsim::app
