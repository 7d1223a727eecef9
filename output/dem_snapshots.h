#pragma once
// ParaView snapshots of a DEM scene, taken as a sensor so that any DEM run can add them:
//   <folder>/particles.pvd  spheres: radius, velocity, angular velocity, force, material, id
//   <folder>/walls.pvd      all mesh walls: wall id, per-triangle force and pressure of the
//                           step, vertex velocities (infinite planes are not drawn)
//   <folder>/snapshots/     the .vtu files they list; on MPI ranks the particles are one
//                           piece per rank (particles_<n>_<rank>.vtu) indexed by a .pvtu
//                           that particles.pvd lists, the walls' loads are summed over ranks
// Each .vtu and .pvd is written atomically, so an interrupted run leaves readable collections.

#include "dem/sensors/sensor.h"
#include "output/pvd_collection.h"
#include "output/vtu_file.h"

#include <filesystem>

namespace beltsim::output {

// The spheres of a scene as VTK vertex cells.
VtuGrid particle_grid(const dem::ParticleStore& p);
// All mesh walls in one grid, with this step's contact loads per triangle.
VtuGrid wall_grid(const dem::SensorContext& c);
// A grid of this rank's particles as <folder>/<stem>.vtu; on MPI ranks (`ranks` not null) as
// one piece per rank, <stem>_<rank>.vtu, each written by its rank, and rank 0's <stem>.pvtu
// indexing them.  Returns the file to open or list, relative to `folder`.
std::string write_particle_pieces(const std::filesystem::path& folder, const std::string& stem,
                                  const VtuGrid& grid, const dem::DomainDecomposition* ranks);

class DemSnapshots final : public dem::Sensor
{
public:
  // Takes a snapshot every `interval` [s] of simulated time, from the first step on.
  DemSnapshots(std::filesystem::path folder, double interval);
  std::string name() const override { return "snapshots"; }
  void record(const dem::SensorContext& c) override;
  std::vector<const dem::TimeSeries*> series() const override { return {}; }
  // Takes a snapshot now, whatever the interval.
  void write(const dem::SensorContext& c);
  std::size_t count() const { return taken_; }
  // Only the time of the next snapshot: a continued run writes its collections afresh into its
  // own folder, where the earlier run's .vtu files are not.
  void write_state(dem::OutputArchive& out) const override { out.put(next_); }
  void read_state(dem::InputArchive& in) override { next_ = in.get<double>(); }

private:
  std::filesystem::path folder_;
  double interval_;
  double next_ = 0.0;
  std::size_t taken_ = 0;           // snapshots of this run, on every rank
  PvdCollection particles_, walls_; // written by rank 0
};

} // namespace beltsim::output
