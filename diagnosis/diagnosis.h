#pragma once
// `beltsim diagnose`'s method on plain traces (docs/diagnosis.md): align the recording, model
// its noise, locate where it differs from the simulation, rank the candidate mechanisms by a
// score test, fit the best one on training cycles and pads, and validate on held-out ones.

#include "diagnosis/diagnosis_input.h"
#include "diagnosis/diagnosis_result.h"

namespace beltsim::diagnosis {

// Throws std::invalid_argument for input it cannot diagnose (too few cycles, mismatched pads).
Diagnosis diagnose(const DiagnosisInput& input, const DiagnosisSettings& settings);

} // namespace beltsim::diagnosis
