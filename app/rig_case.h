#pragma once
// The rig case: the parameters of `beltsim rig`, which `beltsim diagnose` and `beltsim synth`
// read as well, and one run of it with a given seed, material and time step, reduced to the pad
// traces the diagnosis compares.

#include "analysis/phase_average.h"
#include "app/parameters/dem_parameters.h"
#include "app/parameters/material_parameters.h"
#include "app/parameters/pad_parameters.h"
#include "app/parameters/rig_parameters.h"
#include "app/parameters/trough_parameters.h"
#include "diagnosis/mechanism.h"

#include <cstdint>
#include <string>
#include <vector>

namespace beltsim::app {

struct RigRun
{
  // One series per requested pad, from the start of the oscillation (t = 0), each sample
  // stamped at the middle of the interval it averages [s, Pa].
  diagnosis::PadTraces pads;
  analysis::CycleClock clock; // of `pads`: t_start = 0, the case's discarded cycles
  std::size_t particles = 0;
  double seconds = 0.0; // wall time of the run
  bool reused = false;  // read from a run cache (RigRunCache), not simulated
};

// A run and the filled rig it kept (empty if none) as bytes, and back (the packing into
// `packing` when set): for the ranks' broadcasts and the run cache.  Throws std::runtime_error
// for bytes that are not a run.
std::string rig_run_bytes(const RigRun& run, const std::string& packing);
RigRun rig_run_from_bytes(const std::string& bytes, std::string* packing);

// Where a run's packing comes from and where it goes: filled from the seed when `from` is null,
// else read from a filled rig's restart (RigSimulation::write_restart after fill()); `keep`, when
// set, receives the run's own filled rig.  Runs from one packing with different materials differ
// by the material alone, not by another packing (the diagnosis's common random numbers).
struct PackingSource
{
  const std::string* from = nullptr;
  std::string* keep = nullptr;
};

struct RigCase
{
  TroughParameters trough{};
  MaterialParameters material{};
  PadParameters pads{};
  RigParameters rig{};
  DemParameters dem{};

  static void declare(dealii::ParameterHandler& prm);
  // Throws InputError for a bad value or a time step above the stable limit.
  void parse(dealii::ParameterHandler& prm);
  // Throws InputError when the case names a restart file: runs of `run` start from a fill.
  void require_fill() const;

  // Fill (or take `packing.from`) and oscillate for `cycles` cycles with this packing seed,
  // material and time step, and return the pads `pad_names` (canonical; "bottom" and "top" are
  // both sides' means).  Throws dem::Interrupted after Ctrl-C.
  RigRun run(std::uint64_t seed, const MaterialParameters& run_material, double time_step,
             int cycles, const std::vector<std::string>& pad_names, const std::string& label,
             PackingSource packing = {}) const;
};

// The rig's material table (rig::rig_material_table) of a material.
dem::MaterialTable rig_materials(const MaterialParameters& material);

// The material with DEM mechanism `kind`'s parameter changed by `change` (in its units, as
// diagnosis::dem_perturbation names them); throws InputError for a trace mechanism or, for
// size_spread, a material that is not monodisperse.
MaterialParameters with_mechanism(MaterialParameters material, diagnosis::MechanismKind kind,
                                  double change);

// The value of DEM mechanism `kind`'s parameter in `material` (size_spread: 0 for one diameter).
double mechanism_reference(const MaterialParameters& material, diagnosis::MechanismKind kind);

} // namespace beltsim::app
