#include "rig/rig_simulation.h"

#include "dem/core/binary_archive.h"
#include "dem/system/restart.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>

namespace beltsim::rig {
namespace {

constexpr char restart_magic[] = "beltsim rig restart 2";

// How far the rig had got when its restart file was written.
enum class RestartStage : std::uint8_t
{
  filling = 0, // cannot be continued: the fill's stages keep no restartable state
  oscillating = 1,
  filled = 2 // between fill() and oscillate()
};

// Total steps of fill and oscillation, for the ETA.
long planned_steps(const RigSettings& s, double dt, double frequency)
{
  const double t = s.fill.settle_time + s.fill.resettle_time + s.measurement.cycles / frequency;
  return std::lround(t / dt);
}

// The DEM scene's settings with the rig's domain: spilled particles fall out of it.
dem::DemSettings with_rig_domain(dem::DemSettings d, const RigGeometry& g)
{
  const double reach = 0.5 * g.trough.centre_width + g.trough.wing_length + 0.05;
  d.periodic_x = g.periodic;
  d.domain_lower = {g.periodic ? 0.0 : -0.05, -reach, -0.05};
  d.domain_upper = {g.periodic ? g.trough.length : g.trough.length + 0.05, reach, reach + 0.5};
  return d;
}

} // namespace

dem::MaterialTable rig_material_table(const dem::Material& particles,
                                      const dem::PairProperties& particle_pair,
                                      const dem::PairProperties& belt_pair,
                                      const dem::PairProperties& end_wall_pair)
{
  // In RigMaterial's order.
  return dem::particles_and_walls(particles, particle_pair,
                                  {{"belt", belt_pair}, {"end wall", end_wall_pair}});
}

RigSimulation::RigSimulation(const RigSettings& s, const dem::DemSettings& dem,
                             const dem::MaterialTable& materials,
                             const dem::SizeDistribution& sizes, std::unique_ptr<SideAngle> motion,
                             std::ostream* progress)
    : s_(s), dem_(with_rig_domain(dem, s.geometry), materials), sizes_(sizes),
      motion_(std::move(motion)),
      run_(dem_, progress, "rig", planned_steps(s, dem.time_step, motion_->frequency()))
{
  s_.geometry.validate();
  const RigGeometry& g = s_.geometry;
  // Meshes reach two diameters beyond the end walls or the period.
  const double overhang = 2.0 * sizes.max_diameter();
  trough_wall_ = dem_.walls().add_mesh(trough_mesh(g, overhang, belt_material));
  if (!g.periodic) {
    dem_.walls().add_plane({dem::Vec3::Zero(), dem::Vec3::UnitX(), end_wall_material, {}});
    dem_.walls().add_plane(
        {dem::Vec3(g.trough.length, 0.0, 0.0), -dem::Vec3::UnitX(), end_wall_material, {}});
  }
}

void RigSimulation::distribute(const dem::MakeDecomposition& make)
{
  if (make)
    dem_.set_decomposition(make(0.0, s_.geometry.trough.length, s_.geometry.periodic));
}

bool RigSimulation::fill()
{
  run_.set_stage("fill");
  const double start = run_.elapsed_seconds();
  bool finished = true;
  fill_ = trough::fill_trough(dem_, s_.geometry.trough, sizes_, particle_material, s_.fill,
                              [&](long steps) { return finished = run_.advance(steps); });
  fill_seconds_ = run_.elapsed_seconds() - start;
  filled_ = finished;
  return finished;
}

analysis::CycleClock RigSimulation::clock() const
{
  const double f = motion_->frequency();
  return {f, t_start_, s_.measurement.discarded_cycles / f};
}

void RigSimulation::add_sensors()
{
  const RigGeometry& g = s_.geometry;
  const analysis::CycleClock c = clock();
  for (Panel side : both_wings) {
    const int wall = trough_wall_; // pads and profiles select their side by position
    for (const auto& [position, start] :
         {std::pair{"bottom", s_.pads.bottom_start}, std::pair{"top", s_.pads.top_start}}) {
      dem::PressurePadSettings p;
      p.name = std::string(to_string(side)) + " " + position;
      p.wall = wall;
      p.centre = g.point_on_side(side, start + 0.5 * s_.pads.size, 0.5 * g.trough.length);
      p.axis_u = g.up_side(side, g.trough.wing_angle);
      p.axis_v = dem::Vec3::UnitX();
      p.length_u = p.length_v = s_.pads.size;
      p.interval = s_.pads.sample_interval;
      const auto& sensor = dem_.add_sensor(std::make_unique<dem::PressurePad>(p));
      pads_.push_back({p.name, side, start, &sensor});
    }
    dem::LoadProfileSettings l;
    l.name = std::string(to_string(side)) + " profile";
    l.wall = wall;
    l.origin = g.junction(side);
    l.direction = g.up_side(side, g.trough.wing_angle);
    l.bin_width = s_.measurement.bin_width;
    l.n_bins = static_cast<int>(std::floor(g.trough.wing_length / l.bin_width + 1e-9));
    l.lateral_width = g.trough.length;
    // ProfileWindow phases count from t = 0; the cycle starts at t_start.
    const double shift = c.frequency * c.t_start;
    const auto window = [&](const char* name, double phase) {
      dem::ProfileWindow w;
      w.name = name;
      w.t_begin = c.t_start + c.discard;
      w.frequency = c.frequency;
      w.phase_centre = phase + shift - std::floor(phase + shift);
      w.phase_half_width = s_.measurement.phase_half_width;
      return w;
    };
    l.windows = {window("closed", s_.measurement.closed_phase),
                 window("open", s_.measurement.open_phase)};
    profiles_[wing_index(side)] = &dem_.add_sensor(std::make_unique<dem::LoadProfile>(l));
  }
}

void RigSimulation::start_motion()
{
  add_sensors();
  dem_.walls().set_motion(trough_wall_,
                          std::make_unique<TroughSideMotion>(s_.geometry, *motion_, t_start_));
  moving_ = true;
}

bool RigSimulation::oscillate()
{
  run_.set_stage("oscillation");
  const double start = run_.elapsed_seconds();
  if (!moving_) {
    t_start_ = dem_.time();
    step_start_ = dem_.step_count();
    start_motion();
  }
  const double f = motion_->frequency(), dt = dem_.settings().time_step;
  const long total = std::lround(s_.measurement.cycles / f / dt);
  if (checkpoint_cycles_ > 0)
    run_.set_checkpoint(std::lround(checkpoint_cycles_ / f / dt), step_start_, checkpoint_);
  run_.set_status([this] {
    char cycle[32];
    std::snprintf(cycle, sizeof cycle, "cycle %.2f", cycles_run());
    return std::string(cycle);
  });
  const bool finished = run_.advance(std::max(0L, total - (dem_.step_count() - step_start_)));
  oscillation_seconds_ = run_.elapsed_seconds() - start;
  return finished;
}

void RigSimulation::set_checkpoint(int cycles, std::function<void()> write)
{
  checkpoint_cycles_ = cycles;
  checkpoint_ = std::move(write);
}

double RigSimulation::cycles_run() const
{
  if (!moving_)
    return 0.0;
  return (dem_.step_count() - step_start_) * dem_.settings().time_step * motion_->frequency();
}

std::vector<double> RigSimulation::profile_pressure(Panel side, std::size_t w) const
{
  return profiles_[wing_index(side)]->pressure(w);
}

void RigSimulation::write_restart(std::ostream& stream)
{
  dem::OutputArchive out(stream);
  out.put_tag(restart_magic);
  const RestartStage stage = moving_   ? RestartStage::oscillating
                             : filled_ ? RestartStage::filled
                                       : RestartStage::filling;
  out.put(static_cast<std::uint8_t>(stage));
  out.put(t_start_);
  out.put<std::int64_t>(step_start_);
  trough::write_fill_report(out, fill_);
  dem::write_restart(dem_, stream);
}

void RigSimulation::read_restart(std::istream& stream)
{
  dem::InputArchive in(stream);
  try {
    in.expect_tag(restart_magic);
  } catch (const std::runtime_error&) {
    throw std::runtime_error("not a beltsim rig restart file (or one of an older version)");
  }
  if (moving_ || dem_.particles().n_owned() > 0)
    throw std::logic_error("rig restart: read into a fresh rig only");
  const auto stage = static_cast<RestartStage>(in.get<std::uint8_t>());
  if (stage > RestartStage::filled)
    throw std::runtime_error("rig restart: unknown stage " +
                             std::to_string(static_cast<int>(stage)) + " (a corrupt file?)");
  if (stage == RestartStage::filling)
    throw std::runtime_error("rig restart: the file was written during the fill, which cannot be "
                             "continued; rerun the case");
  t_start_ = in.get<double>();
  step_start_ = in.get<std::int64_t>();
  fill_ = trough::read_fill_report(in);
  // The sensors and the motion first: the DEM restart restores their state.
  if (stage == RestartStage::oscillating)
    start_motion();
  filled_ = true;
  dem::read_restart(dem_, stream);
}

} // namespace beltsim::rig
