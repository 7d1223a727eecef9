#pragma once
// Subsection `trough`: the cross-section of the troughed belt and of its fill, declared once for
// `theory`, `rig` and `belt`.  The length along the conveyor is not in it: each command bounds
// the section its own way (`rig/length` between the end walls, `span/idler spacing`) and sets
// `length` itself.

#include "trough/trough_section.h"

#include <deal.II/base/parameter_handler.h>

namespace beltsim::app {

struct TroughParameters : trough::TroughSection
{
  static void declare(dealii::ParameterHandler& prm);
  /// Reads the cross-section (angles into radians); throws InputError if it is inconsistent.
  void parse(dealii::ParameterHandler& prm);
};

} // namespace beltsim::app
