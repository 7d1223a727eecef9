#pragma once
// The paper's findings (Section 5 and the conclusion) evaluated on one rig run: each its value,
// the range the paper gives for it and whether the run lies in it.  A run reports them all; which
// of them a resolution can show is for the tests and scripts/validate_rig.sh to decide
// (docs/validation.md).

#include "rig/rig_results.h"
#include "theory/wedge_pad_pressures.h"

#include <string>
#include <vector>

namespace beltsim::rig {

struct Finding
{
  std::string name; // what the paper states, e.g. "open max in 0.5-1.2 kPa"
  double value;     // of this run, in `unit`
  double low, high; // the paper's range, both ends included, in `unit`
  std::string unit; // "Pa", "m", "Hz" or "1" (a ratio)
  bool met() const { return value >= low && value <= high; }
};

struct FindingInputs
{
  const RigResults& results;
  // Krause-Hettler at the bulk density the fill reached: theory and DEM carry the same mass.
  theory::WedgePadPressures kh;
  double loaded_length;   // L [m]
  double drive_frequency; // [Hz]
  std::string material;   // the paper singles out magnetite's closed state
};

std::vector<Finding> paper_findings(const FindingInputs& in);

} // namespace beltsim::rig
