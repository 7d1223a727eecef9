#pragma once
// Step 6 of the diagnosis, the fit: the named mechanism on the training cycles and pads, refined
// with runs at its estimate, the recording aligned again on the fitted simulation, and the
// partners significant in what it leaves fitted jointly with it (docs/diagnosis.md, step 6).

#include "diagnosis/candidates.h"
#include "diagnosis/cycle_cells.h"
#include "diagnosis/diagnosis_input.h"
#include "diagnosis/diagnosis_result.h"
#include "diagnosis/noise_frame.h"
#include "diagnosis/simulation_model.h"

#include <Eigen/Dense>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace beltsim::diagnosis {

// What the fit works on: the recording as the first alignment puts it, the simulation, and the
// training part of the cells.
struct FitInput
{
  const DiagnosisInput& input;
  const DiagnosisSettings& settings;
  const SimulationModel& model;
  const CycleCells& recording;
  const std::vector<std::size_t>& all; // every cell, and their frame, for the partner search
  const ProjectedFrame& frame;
  std::vector<std::size_t> index; // the training pads' cells
  Eigen::MatrixXd train_shift;    // the phase-shift direction on them
  long first_cycle, train_end;    // the training cycles [first_cycle, train_end)
  std::vector<int> train_pads;
  int bins;
};

// A fit whose CI holds today's model names nothing: what it fits could be no effect.
struct DismissedFit
{
  std::string mechanism, parameter, unit;
  double estimate, low, high, today; // in the parameter's units
};

struct NamedFit
{
  CellEstimate after; // the simulation with every fitted effect (the base if dismissed)
  CycleCells cells;   // the recording as the final fit aligns it
  // Before each fitted partner: the recording as the fit without it aligns it, and that fit.
  std::vector<std::pair<CycleCells, CellEstimate>> without;
  std::optional<DismissedFit> dismissed;
};

// Fits `chosen` and its partners among `candidates`, and fills the estimate, CI, parameter,
// refinements, alignment and partners of `out`.  The mechanisms of runs at estimates go to
// `refinements`, which must outlive the result.
NamedFit fit_named(const Candidate& chosen, const std::vector<Candidate>& candidates,
                   const FitInput& in, Diagnosis& out,
                   std::vector<std::unique_ptr<Mechanism>>& refinements);

} // namespace beltsim::diagnosis
