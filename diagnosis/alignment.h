#pragma once
// Step 1 of the diagnosis: the recording's cycle clock.  The drive frequency is known, but a rig
// at 2.49 Hz instead of 2.5 drifts by a tenth of a cycle in ten cycles, so it is refined by a
// sine fit at frequencies about it; a recording's time origin is arbitrary, so its phase is set
// so that its fundamental (the mean over pads) matches the simulation's.

#include "analysis/phase_average.h"
#include "diagnosis/mechanism.h"

#include <vector>

namespace beltsim::diagnosis {

// The frequency within nominal * (1 +- relative_range) at which a least-squares fit of
// a + sum_h (b_h cos(2 pi h f t) + c_h sin(2 pi h f t)), h = 1..3, to every pad explains the
// most variance: a sine fit at the drive frequency, with the harmonics a pad trace has.
double fit_drive_frequency(const PadTraces& pads, double nominal, double relative_range);

// Phase [cycles, 0..1) of the pads' summed fundamental (the used samples, means removed).
double fundamental_phase(const PadTraces& pads, const analysis::CycleClock& clock);

// The recording's clock: the refined frequency, t_start after the first sample by the phase
// that brings its fundamental onto the simulation's, and the first `discarded_cycles` cycles
// dropped (as the rig drops its start-up cycles).
analysis::CycleClock align_recording(const PadTraces& recording,
                                     const std::vector<PadTraces>& seeds,
                                     const analysis::CycleClock& simulation_clock,
                                     int discarded_cycles, double relative_range);

} // namespace beltsim::diagnosis
