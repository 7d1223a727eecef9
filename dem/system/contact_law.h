#pragma once

#include "dem/contact/contact_model.h"
#include "dem/contact/rolling_resistance.h"
#include "dem/system/coefficient_table.h"

namespace beltsim::dem {

// What the particle and the wall contact loops share: the force model, the rolling resistance
// and the pair coefficients.
struct ContactLaw
{
  const ContactModel& model;
  const RollingResistance* rolling; // nullptr: no rolling resistance
  const CoefficientTable& coefficients;
};

} // namespace beltsim::dem
