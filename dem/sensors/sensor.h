#pragma once

#include "dem/particles/particle_store.h"
#include "dem/system/wall_contacts.h"
#include "dem/walls/wall_set.h"

#include <cstdint>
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
  const std::vector<WallContactRecord>& wall_contacts; // slots per particle, see wall_contacts.h
  // The slots of wall_contacts that hold a contact this step, in particle order: several
  // sensors walk them, and they are far fewer than particles x slots.
  const std::vector<std::uint32_t>& wall_contact_slots;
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

// Calls f(record) for each wall contact of the step, in particle order.
template <class F>
void for_each_wall_contact(const SensorContext& c, F&& f)
{
  for (std::uint32_t slot : c.wall_contact_slots)
    f(c.wall_contacts[slot]);
}

// The reference-frame position of a contact (mesh walls: on the unmoved, undeformed mesh, so a
// sensor moves with its wall) and the compressive force it puts on the wall surface.
struct SurfaceLoad
{
  Vec3 reference_point;
  double normal_force;
};
SurfaceLoad surface_load(const WallSet& walls, const WallContactRecord& r);

} // namespace beltsim::dem
