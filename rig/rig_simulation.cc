#include "rig/rig_simulation.h"

#include "rig/interrupt.h"

#include <cmath>

namespace beltsim::rig {
namespace {

// Total steps of fill and oscillation, for the ETA.
long planned_steps(const RigSettings& s, double dt, double frequency)
{
  const double t = s.fill.settle_time + s.fill.resettle_time + s.measurement.cycles / frequency;
  return std::lround(t / dt);
}

// The DEM scene's settings with the rig's domain: spilled particles fall out of it.
dem::DemSettings with_rig_domain(dem::DemSettings d, const RigGeometry& g)
{
  const double reach = 0.5 * g.base_width + g.side_length + 0.05;
  d.periodic_x = g.periodic;
  d.domain_lower = {g.periodic ? 0.0 : -0.05, -reach, -0.05};
  d.domain_upper = {g.periodic ? g.length : g.length + 0.05, reach, reach + 0.5};
  return d;
}

} // namespace

dem::MaterialTable rig_material_table(const dem::Material& particles,
                                      const dem::PairProperties& particle_pair,
                                      const dem::PairProperties& belt_pair,
                                      const dem::PairProperties& end_wall_pair)
{
  dem::MaterialTable m;
  m.add(particles, particle_pair);
  dem::Material belt = particles, wall = particles;
  belt.name = "belt";
  wall.name = "end wall";
  m.add(belt, particle_pair);
  m.add(wall, particle_pair);
  m.set_pair(particle_material, belt_material, belt_pair);
  m.set_pair(particle_material, end_wall_material, end_wall_pair);
  return m;
}

RigSimulation::RigSimulation(const RigSettings& s, const dem::DemSettings& dem,
                             const dem::MaterialTable& materials,
                             const dem::SizeDistribution& sizes, std::unique_ptr<SideAngle> motion,
                             std::ostream* progress)
    : s_(s), dem_(with_rig_domain(dem, s.geometry), materials), sizes_(sizes),
      motion_(std::move(motion)),
      progress_(progress, planned_steps(s, dem.time_step, motion_->frequency()))
{
  s_.geometry.validate();
  const RigGeometry& g = s_.geometry;
  // Meshes reach two diameters beyond the end walls or the period.
  const double overhang = 2.0 * sizes.max_diameter();
  trough_wall_ = dem_.walls().add_mesh(trough_mesh(g, overhang, belt_material));
  if (!g.periodic) {
    dem_.walls().add_plane({dem::Vec3::Zero(), dem::Vec3::UnitX(), end_wall_material, {}});
    dem_.walls().add_plane(
        {dem::Vec3(g.length, 0.0, 0.0), -dem::Vec3::UnitX(), end_wall_material, {}});
  }
}

bool RigSimulation::advance(long steps)
{
  const double dt = dem_.settings().time_step;
  for (long k = 0; k < steps; ++k) {
    if (InterruptGuard::requested())
      return false;
    // The DEM places walls at the end of the step's position update, so the sides go to t + dt.
    if (left_)
      place_trough(dem_.walls().mesh(trough_wall_), s_.geometry, *left_, *right_, dem_.time() + dt);
    dem_.step();
    progress_.step(dem_.time(), dem_.particles().n_owned());
  }
  return true;
}

bool RigSimulation::fill()
{
  progress_.set_stage("fill");
  const double start = progress_.elapsed_seconds();
  bool finished = true;
  fill_ = fill_rig(dem_, s_.geometry, sizes_, particle_material, s_.fill,
                   [&](long steps) { return finished = advance(steps); });
  fill_seconds_ = progress_.elapsed_seconds() - start;
  return finished;
}

CycleClock RigSimulation::clock() const
{
  const double f = motion_->frequency();
  return {f, t_start_, s_.measurement.discarded_cycles / f};
}

void RigSimulation::add_sensors()
{
  const RigGeometry& g = s_.geometry;
  const CycleClock c = clock();
  for (Side side : both_sides) {
    const int wall = trough_wall_; // pads and profiles select their side by position
    for (const auto& [position, start] :
         {std::pair{"bottom", s_.pads.bottom_start}, std::pair{"top", s_.pads.top_start}}) {
      dem::PressurePadSettings p;
      p.name = std::string(to_string(side)) + " " + position;
      p.wall = wall;
      p.centre = g.point_on_side(side, start + 0.5 * s_.pads.size, 0.5 * g.length);
      p.axis_u = g.up_side(side, g.mean_side_angle);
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
    l.direction = g.up_side(side, g.mean_side_angle);
    l.bin_width = s_.measurement.bin_width;
    l.n_bins = static_cast<int>(std::floor(g.side_length / l.bin_width + 1e-9));
    l.lateral_width = g.length;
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
    profiles_[static_cast<int>(side)] = &dem_.add_sensor(std::make_unique<dem::LoadProfile>(l));
  }
}

bool RigSimulation::oscillate()
{
  progress_.set_stage("oscillation");
  const double start = progress_.elapsed_seconds();
  t_start_ = dem_.time();
  add_sensors();
  left_ = std::make_unique<SideKinematics>(s_.geometry, Side::left, *motion_, t_start_);
  right_ = std::make_unique<SideKinematics>(s_.geometry, Side::right, *motion_, t_start_);
  const long steps =
      std::lround(s_.measurement.cycles / motion_->frequency() / dem_.settings().time_step);
  const bool finished = advance(steps);
  oscillation_seconds_ = progress_.elapsed_seconds() - start;
  return finished;
}

} // namespace beltsim::rig
