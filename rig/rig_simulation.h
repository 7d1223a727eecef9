#pragma once
// The paper's rig as one DEM scene: the walls, the fill, the side motion and the sensors
// (pressure pads and load profiles on both sides).  Materials are numbered by RigMaterial.

#include "analysis/phase_average.h"
#include "dem/sensors/load_profile.h"
#include "dem/sensors/pressure_pad.h"
#include "dem/system/dem_system.h"
#include "dem/system/run_control.h"
#include "rig/rig_geometry.h"
#include "rig/side_motion.h"
#include "trough/trough_fill.h"

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace beltsim::rig {

// Material ids of the rig's MaterialTable.
enum RigMaterial : int
{
  particle_material = 0,
  belt_material = 1, // base and sides
  end_wall_material = 2
};

// A table with the particles' solid for all three and the given pair properties of the
// particles with each other, with the belt and with the end walls.
dem::MaterialTable rig_material_table(const dem::Material& particles,
                                      const dem::PairProperties& particle_pair,
                                      const dem::PairProperties& belt_pair,
                                      const dem::PairProperties& end_wall_pair);

// Pads on each side (the paper's Fig. 5): squares centred along the rig, their lower edge this
// far up the side from the junction.
struct PadLayout
{
  double size = 0.055;           // [m]
  double bottom_start = 0.005;   // [m]
  double top_start = 0.065;      // [m]
  double sample_interval = 1e-3; // [s]
};

struct MeasurementSettings
{
  int cycles = 10;            // oscillation cycles
  int discarded_cycles = 1;   // not averaged (the fill adjusts to the motion)
  double bin_width = 0.01;    // load profile bins along the side [m]
  double closed_phase = 0.25; // steepest sides
  double open_phase = 0.75;   // flattest sides
  double phase_half_width = 0.05;
};

struct RigSettings
{
  RigGeometry geometry;
  trough::FillSettings fill;
  PadLayout pads;
  MeasurementSettings measurement;
};

struct RigPad
{
  std::string name; // "left bottom", ...
  Panel side;
  double start; // lower edge from the junction [m]
  const dem::PressurePad* sensor;
};

class RigSimulation
{
public:
  RigSimulation(const RigSettings& s, const dem::DemSettings& dem,
                const dem::MaterialTable& materials, const dem::SizeDistribution& sizes,
                std::unique_ptr<SideAngle> motion, std::ostream* progress);

  // Spreads the rig over processes in slabs along x (walls and motions replicated on each),
  // before fill() or read_restart(); `make` empty keeps it serial.
  void distribute(const dem::MakeDecomposition& make);
  // Both return false if interrupted.
  bool fill();
  bool oscillate();

  // Restart files: the rig's own state (oscillation start, fill report) followed by the DEM
  // state with its sensors (dem::write_restart).  Written after the fill, or during or after the
  // oscillation; read_restart() then takes the place of fill(), and oscillate() runs the cycles
  // that remain of measurement.cycles, bit-identically to an uninterrupted run (of another rank
  // count: with the same physics).  A rig of another material may read a filled rig's file: it
  // oscillates the same packing.  On ranks as dem::write_restart / read_restart: writing is
  // collective and rank 0's stream holds the file; every rank reads the whole file.
  void write_restart(std::ostream& out);
  void read_restart(std::istream& in);
  // During oscillate(), calls `write` after every `cycles` cycles (0: never).
  void set_checkpoint(int cycles, std::function<void()> write);
  // Cycles of oscillation run so far, including those before a restart.
  double cycles_run() const;

  // What was measured, including the part before a restart.
  const dem::TimeSeries& pad_series(std::size_t k) const { return pads_.at(k).sensor->pressure(); }
  // Load profile [Pa] of a side; window 0 is the closed state, window 1 the open one.
  std::vector<double> profile_pressure(Panel s, std::size_t window) const;

  const trough::FillReport& fill_report() const { return fill_; }
  const std::vector<RigPad>& pads() const { return pads_; }
  const dem::LoadProfile* profile(Panel s) const { return profiles_[wing_index(s)]; }
  // The cycle phase of the oscillation, with the discarded cycles.
  analysis::CycleClock clock() const;
  const SideAngle& motion() const { return *motion_; }
  dem::DemSystem& dem() { return dem_; }
  double oscillation_start() const { return t_start_; }
  double fill_seconds() const { return fill_seconds_; }
  // Of the oscillation in this run (not before a restart) [s].
  double oscillation_seconds() const { return oscillation_seconds_; }
  const RigSettings& settings() const { return s_; }

private:
  void add_sensors();
  void start_motion();

  RigSettings s_;
  dem::DemSystem dem_;
  const dem::SizeDistribution& sizes_;
  std::unique_ptr<SideAngle> motion_;
  int trough_wall_ = -1;
  dem::RunControl run_;
  trough::FillReport fill_;
  std::vector<RigPad> pads_;
  std::array<const dem::LoadProfile*, 2> profiles_{};
  double t_start_ = 0.0;
  long step_start_ = 0; // DEM step count at the start of the oscillation
  bool filled_ = false; // fill() finished (or a restart was read)
  bool moving_ = false; // the oscillation has started (or was restored)
  double fill_seconds_ = 0.0, oscillation_seconds_ = 0.0;
  int checkpoint_cycles_ = 0;
  std::function<void()> checkpoint_;
};

} // namespace beltsim::rig
