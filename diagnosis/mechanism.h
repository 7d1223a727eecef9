#pragma once
// A candidate for the physics a simulation leaves out (docs/diagnosis.md, step 4).  Each has one
// parameter, in an internal coordinate u whose zero is today's model, and acts on simulated
// traces: sensor and rig-drive mechanisms as an exact operator, DEM mechanisms through a
// perturbed simulation with the same seeds.  The names are fixed (issue 14): tests and users
// address them.

#include "analysis/series.h"

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace beltsim::diagnosis {

// One seed's traces from the start of the oscillation, one series per pad.
using PadTraces = std::vector<analysis::Series>;

enum class MechanismKind
{
  rolling_resistance,
  cohesion,
  end_wall_friction,
  belt_friction,
  rig_compliance,
  size_spread,
  sensor_gain,
  sensor_nonlinearity,
  sensor_hysteresis,
  sensor_creep,
  sensor_saturation,
  sensor_noise,
};

inline constexpr std::array<std::string_view, 12> mechanism_names = {
    {"rolling_resistance", "cohesion", "end_wall_friction", "belt_friction", "rig_compliance",
     "size_spread", "sensor_gain", "sensor_nonlinearity", "sensor_hysteresis", "sensor_creep",
     "sensor_saturation", "sensor_noise"}};

std::string_view mechanism_name(MechanismKind kind);
// Throws std::invalid_argument naming the valid mechanisms.
MechanismKind mechanism_kind(std::string_view name);
// Whether its signature needs perturbed DEM runs (otherwise an operator on the traces gives it).
bool needs_simulation(MechanismKind kind);

class Mechanism
{
public:
  virtual ~Mechanism() = default;

  virtual MechanismKind kind() const = 0;
  std::string name() const { return std::string(mechanism_name(kind())); }
  // The .prm path of the reported parameter, or its documented sensor name, and its unit.
  virtual std::string parameter() const = 0;
  virtual std::string unit() const = 0;
  // The reported parameter at internal coordinate u (u = 0: today's model).
  virtual double reported(double u) const = 0;
  // A change of u whose effect is well resolved: the secant that gives the signature.
  virtual double step() const = 0;
  // The physical range of u.
  virtual double lower() const = 0;
  virtual double upper() const = 0;
  // Seed `seed`'s traces had the effect been of size u.
  virtual PadTraces apply(const PadTraces& pads, std::size_t seed, double u) const = 0;
  // A signature from perturbed runs carries their noise, which chi^2(u) does not see: the seeds
  // whose runs it has (none for an exact operator), and the mechanism without seed k's run.
  virtual std::vector<std::size_t> signature_seeds() const { return {}; }
  virtual std::unique_ptr<Mechanism> without_run(std::size_t seed) const;
};

} // namespace beltsim::diagnosis
