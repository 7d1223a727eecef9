#pragma once
// Subsection `diagnosis` of `beltsim diagnose`: the recordings (`--recording "PAD=FILE"` on the
// command line, repeated, sets `diagnosis/recordings`), the seeds, the candidate mechanisms and the
// settings of the method (docs/diagnosis.md).

#include "diagnosis/diagnosis.h"
#include "diagnosis/mechanism.h"
#include "recordings/pad_recording.h"

#include <deal.II/base/parameter_handler.h>
#include <filesystem>
#include <vector>

namespace beltsim::app {

struct DiagnosisParameters
{
  std::vector<recordings::PadRecording> recordings; ///< read, in SI, one per pad
  int seeds = 6;                  ///< packings of the case: the mean and the packing spread
  int signature_seeds = 3;        ///< the first seeds, rerun perturbed for each DEM mechanism
  bool poured_signatures = true; ///< `signature packing = poured`: perturbed runs fill again
  std::vector<diagnosis::MechanismKind> mechanisms;
  int simulated_cycles = 0;        ///< 0: as many as the longest recording holds
  std::filesystem::path run_cache; ///< empty: none (RigRunCache)
  diagnosis::DiagnosisSettings settings;

  static void declare(dealii::ParameterHandler& prm);
  /// Reads the subsection and the recording files; throws InputError naming the parameter or
  /// the file (with its line), the value and what is allowed.  `frequency` is the drive's [Hz].
  void parse(dealii::ParameterHandler& prm, double frequency);
  /// Cycles each simulation runs.
  int cycles_to_simulate(double frequency) const;
};

} // namespace beltsim::app
