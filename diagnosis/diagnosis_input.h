#pragma once
// What `beltsim diagnose`'s method takes: the recording, the simulation's seeds, the candidate
// mechanisms, the runs it may make, and its settings.

#include "analysis/phase_average.h"
#include "diagnosis/mechanism.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace beltsim::diagnosis {

struct DiagnosisSettings
{
  int phase_bins = 20;             // fewer if the recording has under two samples per bin and cycle
  int discarded_cycles = 1;        // of the recording, from its first sample
  double frequency_range = 0.02;   // relative, about the simulation's drive frequency
  double alpha = 0.01;             // of the global test
  double inseparable_cosine = 0.9; // |cos| of two projected signatures above it: not separable
  double separation_lm = 9.0;      // LM lead over such a partner that still names the best
  double explained_share = 0.5;    // of the excess chi^2 the best candidate must explain
  int gap_cycles = 1;              // between training and held-out cycles
  double heldout_share = 0.3;      // of the recording's cycles, the last ones
  int heldout_pad = -1;            // index into the pads; -1: the last
  int refinements = 2;             // at most, of the chosen mechanism's secant (Refinement)
  // Candidates scoring at least this share of the best's LM are scored again at their one-step
  // estimates (the contest, where Refinement makes runs; none with refinements = 0).
  double contest_share = 0.5;
  int partners = 2; // at most, found and fitted besides the named mechanism
};

// Simulations at a candidate's estimate `value` (in its parameter's units), for the contest and
// the fit: the mechanism whose signature is the secant through today's runs and runs at that
// value, its internal coordinate the parameter's change, or nullptr where the signature is exact
// already (the sensor operators) or the runs cannot be made.  `chosen` may be an earlier
// refinement.
using Refinement = std::function<std::unique_ptr<Mechanism>(const Mechanism& chosen, double value)>;

struct DiagnosisInput
{
  std::vector<std::string> pads;         // names, in the order of the traces
  PadTraces recording;                   // one series per pad [s, Pa]
  std::vector<PadTraces> simulation;     // per seed, one series per pad, from the oscillation
  analysis::CycleClock simulation_clock; // of the simulation
  std::vector<const Mechanism*> mechanisms;
  Refinement refine; // empty: the first estimate is final
};

} // namespace beltsim::diagnosis
