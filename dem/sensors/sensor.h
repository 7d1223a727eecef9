#pragma once

#include "dem/particles/particle_store.h"
#include "dem/system/wall_contacts.h"
#include "dem/walls/wall_set.h"

#include <string>
#include <vector>

namespace beltsim::dem {

// What a sensor sees at the end of a step.  Sensors read the owned particles and the wall
// contact records only; under MPI each rank would accumulate locally and the time series be
// reduced over ranks at sampling time.
struct SensorContext
{
  double time;
  double dt;
  const ParticleStore& particles;
  const WallSet& walls;
  const WallContactList& wall_contacts;
  std::size_t pair_contacts;
  std::size_t wall_contact_count;
};

struct TimeSeries
{
  std::string name;
  std::string unit;
  std::vector<double> time;
  std::vector<double> value;
};

class Sensor
{
public:
  virtual ~Sensor() = default;
  virtual void record(const SensorContext& c) = 0;
  virtual std::vector<const TimeSeries*> series() const = 0;
};

} // namespace beltsim::dem
