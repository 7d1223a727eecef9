#pragma once

#include "dem/sensors/sensor.h"

namespace beltsim::dem {

// Time series of translational and rotational kinetic energy [J], the number of particle-particle
// and particle-wall contacts, and the coordination number 2 N_pp / N [-].
class ContactMonitor final : public Sensor
{
public:
  explicit ContactMonitor(double interval);
  std::string name() const override { return "contact monitor"; }
  void record(const SensorContext& c) override;
  std::vector<const TimeSeries*> series() const override
  {
    return {&kinetic_, &rotational_, &pair_contacts_, &wall_contacts_, &coordination_};
  }
  const TimeSeries& kinetic_energy() const { return kinetic_; }
  const TimeSeries& rotational_energy() const { return rotational_; }
  const TimeSeries& coordination_number() const { return coordination_; }
  void write_state(OutputArchive& out) const override;
  void read_state(InputArchive& in) override;

private:
  double interval_;
  double next_ = 0.0;
  TimeSeries kinetic_, rotational_, pair_contacts_, wall_contacts_, coordination_;
};

} // namespace beltsim::dem
