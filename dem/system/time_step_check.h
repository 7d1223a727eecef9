#pragma once

#include "dem/contact/contact_model.h"
#include "dem/materials/material_table.h"
#include "dem/particles/particle_store.h"
#include "dem/system/coefficient_table.h"

#include <string>

namespace beltsim::dem {

struct TimeStepCheck
{
  double limit;    // the smallest Rayleigh time (Hertz) or contact period (linear) [s]
  double fraction; // time step / limit
  std::string message;
};

// Checks dt against the minimum critical time over the materials of the particles present and
// all their pairs; throws std::runtime_error (with the limit in the message) when
// dt > max_fraction * limit.
TimeStepCheck check_time_step(double dt, double max_fraction, const ContactModel& model,
                              const MaterialTable& materials, const CoefficientTable& coefficients,
                              const ParticleStore& particles);

} // namespace beltsim::dem
