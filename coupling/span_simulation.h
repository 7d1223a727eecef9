#pragma once
// One or more idler spans of the running, troughed belt carrying a bulk solid: the deal.II FE belt
// and the DEM two-way coupled.  The scene: the FE belt's top face as the DEM's belt wall (a
// BeltWaveMotion), the fill, the speed ramp and the sensors; the coupling loop alternates DEM
// windows with FE solves until the belt shape and its load stop changing beyond their noise.
//
// On MPI ranks the DEM runs on slabs along x and the FE belt, serial, on rank 0 alone: every
// rank runs the same coupling loop, the belt loads and the stresses are summed over the ranks,
// rank 0 solves, and every rank takes its belt shapes and its verdict on convergence
// (DomainDecomposition::broadcast), so that all ranks blend, stop and write alike.

#include "coupling/aitken_relaxation.h"
#include "coupling/belt_load_sampler.h"
#include "coupling/belt_wall.h"
#include "coupling/belt_wave_motion.h"
#include "coupling/coarse_grained_stress.h"
#include "dem/particles/size_distribution.h"
#include "dem/system/dem_system.h"
#include "dem/system/run_control.h"
#include "fem/belt_span.h"
#include "trough/trough_fill.h"

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace beltsim::coupling {

enum class CouplingMode
{
  steady,    // DEM windows of whole transits, FE solve, Aitken relaxation, blend
  staggered, // an FE solve every few DEM steps with the loads of those steps
  rigid      // no FE: the belt keeps its idler shape along the whole span (the control)
};

struct CouplingSettings
{
  CouplingMode mode = CouplingMode::steady;
  Frame frame = Frame::belt;
  double window_transits = 1.0; // DEM window per iteration, in transits a / v [-]
  double relaxation = 0.5;      // Aitken's first factor [-]
  double ramp_time = 0.05;      // a new shape blends into the DEM belt over this [s]
  double tolerance = 0.02;      // on the relative changes of belt displacement and load [-]
  int max_iterations = 8;
  long stagger_steps = 5000; // staggered: DEM steps per FE solve
};

struct SpanSettings
{
  fem::BeltSpanParameters belt; // belt.trough.length is the idler spacing a
  int spans = 1;                // idler spans in the periodic DEM box
  CouplingSettings coupling;
  trough::FillSettings fill;
  double speed_ramp_time = 0.2; // the belt speed rises from 0 to v over this after the fill [s]
  WingBins bins;
  double stress_width = 0.005;   // coarse-graining kernel's standard deviation [m]
  double probe_height = 0.5;     // K probes this fraction of the loaded wing length up [-]
  long stress_sample_steps = 20; // DEM steps between stress samples
  double bottom_pad = 0.005, top_pad = 0.065, pad_length = 0.055; // pad means up each wing [m]
};

// One coupling iteration, as printed and written to the history.
struct IterationRecord
{
  int iteration = 0;
  double displacement_change = 0.0; // |u_FE - u_DEM| / |u_FE| of this window's FE solve [-]
  double load_change = 0.0;         // |L_k - L_(k-1)| / |L_k| [-]
  double displacement_noise = 0.0;  // the same changes expected from window noise alone [-]
  double load_noise = 0.0;
  double relaxation = 0.0;
  double midspan_sag = 0.0; // of the shape the DEM ran on [m]
  double dem_seconds = 0.0, fe_seconds = 0.0;
};

// Along-span profiles of the converged (or last) window, bins of a / n.
struct SpanProfiles
{
  std::vector<double> x;                                  // bin centres [m]
  std::array<std::vector<double>, 2> wing_pressure;       // mean over the loaded length [Pa]
  std::array<std::vector<double>, 2> bottom_pad, top_pad; // pad-sized means [Pa]
  std::array<std::vector<double>, 2> lateral_ratio;       // K at each wing's probe [-]
  std::array<double, 2> rigid_lateral_ratio{};            // K of the rigid window, span mean [-]
  // Standard errors of one bin's value from the window's two halves (pooled over the bins).
  std::array<double, 2> wing_pressure_error{}, lateral_ratio_error{};
  std::vector<double> pressure_across;                  // bin centres up the wing [m]
  std::array<std::vector<double>, 2> wing_pressure_map; // [along * across] [Pa]
  // Each span of the box on its own (one entry for a single span): the profiles and their pooled
  // standard errors, so that the spans of a multi-span box can be compared.
  std::vector<std::array<std::vector<double>, 2>> span_wing_pressure, span_lateral_ratio;
  std::array<double, 2> span_wing_pressure_error{}, span_lateral_ratio_error{};
  std::vector<double> belt_x, centre_sag, wing_rotation; // FE [m, m, rad]
};

struct SpanResults
{
  bool converged = false;
  int iterations = 0;
  std::vector<IterationRecord> history;
  SpanProfiles profiles;
  trough::FillReport fill;         // fill.lost: spilled over the wing edges while filling
  double material_weight = 0.0;    // m g of the particles on the belt [N]
  double belt_vertical_load = 0.0; // mean vertical force of the material on the belt [N]
  // Per idler span:
  double flexure_energy = 0.0;   // mean belt power / v [N]
  double flexure_momentum = 0.0; // -sum f . t over the FE vertices [N]
  double dissipation = 0.0;      // mean power the contacts absorb / v [N]
  double gravity_work = 0.0;     // mean power of gravity / v: a compacting bed's share [N]
  // Over the whole box: mean x-force of the material on the belt [N].
  double net_longitudinal_force = 0.0;
  // Standard errors of the three per span, from the window's halves [N].
  double flexure_energy_error = 0.0, flexure_momentum_error = 0.0, dissipation_error = 0.0;
  std::vector<double> roll_forces;       // loaded: centre, left, right [N]
  std::vector<double> empty_roll_forces; // the empty belt's
  std::size_t particles_lost = 0;        // left the belt after the fill
  double dem_seconds = 0.0, fe_seconds = 0.0, coupling_seconds = 0.0;
};

class SpanSimulation
{
public:
  // `ranks`: the DEM's decomposition over MPI ranks (app/world_decomposition.h); empty: serial.
  SpanSimulation(const SpanSettings& s, const dem::DemSettings& dem,
                 const dem::MaterialTable& materials, const dem::SizeDistribution& sizes,
                 std::ostream* progress, const dem::MakeDecomposition& ranks = {});

  // Fill, speed ramp and coupling iterations; false if Ctrl-C stopped it (the results then
  // describe the last complete window).
  bool run();
  // Restart files: the coupling state (the iteration reached, the belt shape the DEM runs on,
  // the relaxation's memory, the history so far) followed by the DEM state with its belt motion
  // and sensors (dem::write_restart).  Written during the iterations; read_restart() then takes
  // the place of the fill and the speed ramp, and run() goes on with the next window (a window
  // that Ctrl-C cut short is run again whole).  On ranks as dem::write_restart / read_restart:
  // writing is collective and rank 0's stream holds the file (its coupling state, which the
  // ranks share: shapes and verdicts are rank 0's); every rank reads the whole file.
  void write_restart(std::ostream& out);
  void read_restart(std::istream& in);
  // Calls `write` after every completed iteration.
  void set_checkpoint(std::function<void()> write) { checkpoint_ = std::move(write); }
  // Whether the run has reached the iterations (only then can a restart file be continued).
  bool iterating() const { return iterating_; }
  const SpanResults& results() const { return results_; }

  dem::DemSystem& dem() { return dem_; }
  const dem::DemSystem& dem() const { return dem_; }
  // The FE belt: on rank 0 only, which solves it for all.
  const fem::BeltSpan& belt() const;
  const BeltWaveMotion& motion() const { return *motion_; }
  const SpanSettings& settings() const { return s_; }
  // The trough on the belt's top face in DEM coordinates: the fill's and the bins' datum.
  const trough::TroughSection& top_face() const { return top_; }
  // Transit time a / v [s] and the DEM steps of one window.
  double transit_time() const;
  long window_steps() const;

private:
  struct Window
  {
    BeltLoadWindow whole, first_half, second_half;
    double dem_seconds = 0.0;
  };
  bool fill();
  // One coupling iteration after its window; returns whether it converged.
  bool iterate(const Window& w);
  bool run_window(Window& w);
  // FE solve under the self-weight and the loads; returns the lab-frame shape (on ranks
  // collective: rank 0 solves, every rank gets the shape).
  PeriodicBeltField solve(const fem::BeltLoads& loads);
  // Rank 0's values on every rank, in place (nothing when serial; collective).
  void share(std::vector<double>& values) const;
  void measure(const Window& w);

  SpanSettings s_;
  dem::DemSystem dem_;
  const dem::SizeDistribution& sizes_;
  std::unique_ptr<fem::BeltSpan> belt_; // null on the ranks other than 0
  fem::BeltSurface reference_;
  trough::TroughSection top_;
  std::unique_ptr<BeltWall> wall_;
  BeltWaveMotion* motion_ = nullptr;
  BeltLoadSampler* sampler_ = nullptr;
  // The window's first and second half, and both: their difference is the window's noise.
  std::unique_ptr<CoarseGrainedStress> stress_first_, stress_second_, stress_;
  int belt_wall_ = -1;
  dem::RunControl run_;
  std::ostream* progress_;
  SpanResults results_;
  std::array<double, 2> rigid_k_{};
  // The iteration state, kept between windows (and in restart files).
  bool iterating_ = false;
  int next_iteration_ = 1;
  bool shape_pending_ = false; // steady: current_ is solved but not yet blended into the belt
  std::size_t removed_after_fill_ = 0;
  PeriodicBeltField current_;               // the shape the DEM runs on
  std::vector<Eigen::Vector3d> last_loads_; // binned loads of the last window
  std::unique_ptr<AitkenRelaxation> aitken_;
  std::function<void()> checkpoint_;
};

} // namespace beltsim::coupling
