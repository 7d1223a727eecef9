#pragma once

#include "dem/core/binary_archive.h"
#include "dem/particles/particle_store.h"
#include "dem/system/domain_decomposition.h"
#include "dem/walls/wall_contact_list.h"
#include "dem/walls/wall_set.h"

#include <string>
#include <vector>

namespace beltsim::dem {

// What a sensor sees at the end of a step.  Sensors read the owned particles and the wall
// contact records only; under a domain decomposition each rank sees its own, and the sensor sums
// over the ranks (sum_over_ranks, collective) before it accumulates or stores: a sensor's state
// must be the same on every rank, since a restart file keeps one copy (dem::write_restart
// checks).
struct SensorContext
{
  double time;
  double dt;
  const ParticleStore& particles;
  const WallSet& walls;
  const WallContactList& wall_contacts;
  std::size_t pair_contacts;
  std::size_t wall_contact_count;
  double contact_power; // DemSystem::contact_power() [W]
  // The counts and the power above are this rank's.  Null when serial.
  const DomainDecomposition* decomposition = nullptr;

  // Sums over the ranks in place; every rank must call it at the same step.
  void sum_over_ranks(std::span<double> values) const
  {
    if (decomposition)
      decomposition->sum(values);
  }
};

struct TimeSeries
{
  std::string name;
  std::string unit;
  std::vector<double> time;
  std::vector<double> value;
};

// Something that measures a DEM run at the end of every step.  A sensor owns what it has
// measured, restart files included: dem::write_restart stores each sensor's state under its
// name, so a continued run measures on as if it had never stopped.
class Sensor
{
public:
  virtual ~Sensor() = default;
  // Unique within a scene: it finds the sensor's state in a restart file.
  virtual std::string name() const = 0;
  virtual void record(const SensorContext& c) = 0;
  virtual std::vector<const TimeSeries*> series() const = 0;
  virtual void write_state(OutputArchive& out) const = 0;
  virtual void read_state(InputArchive& in) = 0;
};

void write_series(OutputArchive& out, const TimeSeries& s);
void read_series(InputArchive& in, TimeSeries& s);

} // namespace beltsim::dem
