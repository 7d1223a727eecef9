#pragma once
// Subsections `rig` (geometry and side motion), `fill` and `measurement` of `beltsim rig`.  The
// mean side angle and the loaded side length are the theory's `trough/wing angle` and
// `trough/loaded wing length`, the pad size is `pads/length`: one value for both.

#include "rig/rig_simulation.h"
#include "rig/side_motion.h"

#include <deal.II/base/parameter_handler.h>
#include <memory>
#include <string>

namespace beltsim::app {

struct RigParameters
{
  rig::RigSettings settings; ///< geometry angles/lengths from `trough` are filled in by parse()
  rig::DriveSettings drive;
  std::string angle_table;   ///< CSV of time [s], side angle [deg]; empty: the drive
  std::string restart_file;  ///< `restart/file`: continue from it; empty: a fresh run
  int checkpoint_cycles = 0; ///< `restart/checkpoint interval`: write restart.bin every so many

  static void declare(dealii::ParameterHandler& prm);
  /// Reads `rig`, `fill`, `measurement` with β₀, L and the pad size given; throws InputError.
  void parse(dealii::ParameterHandler& prm, double mean_side_angle, double loaded_side_length,
             double surcharge_angle, double pad_size);
  /// The side motion the parameters describe.
  std::unique_ptr<rig::SideAngle> make_motion() const;
};

} // namespace beltsim::app
