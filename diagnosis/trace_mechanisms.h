#pragma once
// The mechanisms whose effect on a pad trace is an operator on the simulated trace itself: the
// sensor's (gain, non-linearity, unloading hysteresis, creep, saturation, noise floor) and the
// rig drive's under-travel.  Applied to the simulated traces they give the traces had the effect
// been there; `beltsim synth` conceals them in recordings with the same operators.

#include "analysis/phase_average.h"
#include "diagnosis/mechanism.h"

#include <memory>
#include <vector>

namespace beltsim::diagnosis {

// What the operators need to know of the simulated traces they act on.
struct TraceContext
{
  analysis::CycleClock clock;    // of the traces
  double reference_pressure = 0; // the sensor's calibration pressure: the mean over pads [Pa]
  double peak_pressure = 0;      // highest phase-averaged pad pressure [Pa]
  double stroke = 0;             // rig/stroke of the simulation [m]
};

// The context of the simulation's seeds (means over seeds and pads).
TraceContext trace_context(const std::vector<PadTraces>& seeds, const analysis::CycleClock& clock,
                           double stroke);

// The operator mechanism `kind`; throws std::invalid_argument for a DEM mechanism.
std::unique_ptr<Mechanism> make_trace_mechanism(MechanismKind kind, const TraceContext& context);

} // namespace beltsim::diagnosis
