#pragma once
// What the calibration searches share about their trials: a heap too flat to fit fails the
// trial, not the search, and the best trial so far is the measured one with the least miss.

#include "calibration/heap_slope.h"

#include <vector>

namespace beltsim::calibration {

/// Runs `measure(trial)`, which fills in what the trial measures.  A heap too flat to fit marks
/// the trial failed, with the reason, instead of ending the search.
template <class Trial, class Measure>
Trial measured_or_failed(Trial trial, Measure&& measure)
{
  try {
    measure(trial);
  } catch (const HeapTooFlat& e) {
    trial.failed = true;
    trial.note = e.what();
  }
  return trial;
}

/// Appends `trial` to `trials` and makes it the `best` if `miss` ranks it first.  A failed trial
/// replaces no measured one: what it measured is unknown.
template <class Trial, class Miss>
void record_trial(std::vector<Trial>& trials, Trial& best, const Trial& trial, Miss&& miss)
{
  trials.push_back(trial);
  if (trials.size() == 1 || (!trial.failed && (best.failed || miss(trial) < miss(best))))
    best = trial;
}

} // namespace beltsim::calibration
