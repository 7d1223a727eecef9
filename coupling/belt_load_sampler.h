#pragma once
// What the bulk solid does to the running belt, accumulated over a measuring window: the force on
// every FE surface vertex (in the lab frame, where the FE solves), the wing pressure along the
// span and up each wing, the power the belt puts into the material and the power the contacts
// absorb.  A DEM sensor: it reads the belt's wall contacts after every step.  On MPI ranks each
// rank books its own particles' contacts, and window() sums them over the ranks.

#include "coupling/belt_wave_motion.h"
#include "dem/sensors/sensor.h"
#include "fem/belt_loads.h"
#include "trough/trough_section.h"

#include <array>
#include <vector>

namespace beltsim::coupling {

struct WingBins
{
  std::size_t along = 20;     // bins over the span [-]
  double across_width = 0.01; // bin width up each wing from the junction [m]
  double across_length = 0.2; // bins cover this far up the wing [m]
};

// Window means (the sampler's integrals divided by the window's duration).
struct BeltLoadWindow
{
  double duration = 0.0; // [s]
  fem::BeltLoads loads;  // mean force of the material on each FE surface vertex, per span [N]
  // [wing][along * n_across + across] [Pa]; `along` runs over the bins of all spans in the box.
  std::array<std::vector<double>, 2> wing_pressure;
  double belt_power = 0.0;                  // mean sum of F . v_wall over belt contacts [W]
  double absorbed_power = 0.0;              // mean power all contacts store or dissipate [W]
  double gravity_power = 0.0;               // mean power of gravity on the particles [W]
  dem::Vec3 belt_force = dem::Vec3::Zero(); // mean total force of the material on the belt [N]
};

// The means over the part of `whole` that came after `part` (a window's second half).
BeltLoadWindow remainder(const BeltLoadWindow& whole, const BeltLoadWindow& part);

class BeltLoadSampler final : public dem::Sensor
{
public:
  // `top_face`: the trough on the belt's top face in DEM coordinates; `fe` the FE surface the
  // loads go to (its last row the first's periodic twin).
  BeltLoadSampler(const BeltWall& wall, const BeltWaveMotion& motion, int belt_wall_id,
                  const trough::TroughSection& top_face, const fem::BeltSurface& fe,
                  const WingBins& bins, const dem::Vec3& gravity);

  // Starts a new window.
  void reset();
  // The window so far.  On ranks collective (every rank calls it at the same step): it first
  // adds what the ranks booked since the last call, summed over them, to the window's sums, which
  // are then the same on every rank.
  BeltLoadWindow window();
  const WingBins& bins() const { return bins_; }
  std::size_t across_bins() const { return n_across_; }

  std::string name() const override { return "belt loads"; }
  void record(const dem::SensorContext& c) override;
  std::vector<const dem::TimeSeries*> series() const override { return {}; }
  void write_state(dem::OutputArchive& out) const override;
  void read_state(dem::InputArchive& in) override;

private:
  // Lab-frame distance of a reference point up a wing from its junction, or < 0 off the wings.
  double up_wing(const dem::Vec3& reference_point, int& wing) const;

  // What the contacts put into the window [N s, J].
  struct Sums
  {
    std::vector<dem::Vec3> impulse;          // per FE vertex
    std::array<std::vector<double>, 2> wing; // normal impulse per bin
    double belt_work = 0.0, absorbed_work = 0.0, gravity_work = 0.0;
    dem::Vec3 belt_impulse = dem::Vec3::Zero();

    void clear();
    // All of it as one run of doubles (for the sum over the ranks), and back added.
    std::vector<double> flat() const;
    void add_flat(const std::vector<double>& values);
  };

  const BeltWall& wall_;
  const BeltWaveMotion& motion_;
  int wall_id_;
  trough::TroughSection top_;
  std::size_t fe_columns_, fe_rows_;
  dem::Vec3 gravity_;
  WingBins bins_;
  std::size_t n_across_;
  double duration_ = 0.0; // every rank steps alike
  Sums sums_;             // of the window (on ranks: up to the last window())
  // On ranks: this rank's contacts since the last window(), and the ranks' reduction.
  Sums unsummed_;
  const dem::DomainDecomposition* ranks_ = nullptr;
};

} // namespace beltsim::coupling
