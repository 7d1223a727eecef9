#pragma once
// Subsections `rig` (length, boundary and side motion), `fill` and `measurement` of `beltsim rig`.
// The cross-section is the `trough` of every command (the mean side angle is `trough/wing
// angle`), the pad size is `pads/length`: one value for theory and rig.

#include "rig/rig_simulation.h"
#include "rig/side_motion.h"
#include "trough/trough_section.h"

#include <deal.II/base/parameter_handler.h>
#include <memory>
#include <string>

namespace beltsim::app {

struct RigParameters
{
  rig::RigSettings settings; ///< the geometry's cross-section comes from `trough`
  rig::DriveSettings drive;
  std::string angle_table;   ///< CSV of time [s], side angle [deg]; empty: the drive
  std::string restart_file;  ///< `restart/file`: continue from it; empty: a fresh run
  int checkpoint_cycles = 0; ///< `restart/checkpoint interval`: write restart.bin every so many

  static void declare(dealii::ParameterHandler& prm);
  /// Reads `rig`, `fill`, `measurement` with the trough and the pad size given; throws
  /// InputError.
  void parse(dealii::ParameterHandler& prm, const trough::TroughSection& trough, double pad_size);
  /// The side motion the parameters describe.
  std::unique_ptr<rig::SideAngle> make_motion() const;
};

} // namespace beltsim::app
