#pragma once
// Filling a trough with the DEM bulk solid as the paper filled its rig (Section 3): pour, settle,
// shape the surface to the surcharge angle with the material edge L up each wing, settle again.
// The rig and the coupled span both fill this way, so it lives with the trough, not in a scene.

#include "dem/core/binary_archive.h"
#include "dem/particles/lammps_dump.h"
#include "dem/particles/size_distribution.h"
#include "dem/system/dem_system.h"
#include "trough/trough_section.h"

#include <cstdint>
#include <functional>

namespace beltsim::trough {

enum class FillMethod
{
  lattice, // jittered cubic lattice below overfill × the target surface
  pour,    // random non-overlapping positions up to pour_height, as LIGGGHTS's insert/pack
  given    // the particles of `given` with their velocities (a LIGGGHTS packing), then settled
};

struct FillSettings
{
  FillMethod method = FillMethod::pour;
  // Lattice: particles are generated below `overfill` times the target surface height, so that
  // the settled bed (denser than the lattice) still reaches the target surface everywhere.
  double overfill = 1.5;
  // Pour: random sequential insertion inside the trough's cross-section (continued upwards)
  // between z = 0 and pour_height, aiming at this solid fraction; they rain into the trough.
  double pour_height = 0.25;  // [m]
  double pour_fraction = 0.4; // [-]
  double settle_time = 0.5;   // [s] first settling
  double resettle_time = 0.3; // [s] settling after shaping
  // Given: positions in the trough's frame [m], radii [m] and velocities [m/s].
  std::vector<dem::DumpParticle> given;
  std::uint64_t seed = 1;
};

struct FillReport
{
  std::size_t generated = 0;
  std::size_t removed_by_shaping = 0; // centres above the target surface
  std::size_t lost = 0;               // left the domain while settling (spilled)
  std::size_t particles = 0;
  double mass = 0.0;           // [kg]
  double bulk_density = 0.0;   // mass / (fill cross-section area × trough length) [kg/m³]
  double kinetic_energy = 0.0; // at the end of the second settling [J]
};

// The report in a restart file: the rig and the span both carry it, in this layout.
void write_fill_report(dem::OutputArchive& out, const FillReport& report);
FillReport read_fill_report(dem::InputArchive& in);

// Advances the DEM by a number of steps; returns false if the run was interrupted.
using Stepper = std::function<bool(long steps)>;

// Fills the empty trough `t`, whose centre panel's surface is the DEM's z = 0 and which runs from
// x = 0 to t.length.  `material` is the particles' material id.
FillReport fill_trough(dem::DemSystem& dem, const TroughSection& t,
                       const dem::SizeDistribution& sizes, int material, const FillSettings& s,
                       const Stepper& advance);

} // namespace beltsim::trough
