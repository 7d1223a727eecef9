#include "rig/rig_simulation.h"

#include "dem/system/restart.h"
#include "rig/interrupt.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <istream>
#include <ostream>
#include <stdexcept>

namespace beltsim::rig {
namespace {

constexpr char restart_magic[] = "beltsim rig restart 1";

template <class T>
void put(std::ostream& out, const T& v)
{
  out.write(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
T get(std::istream& in)
{
  T v;
  if (!in.read(reinterpret_cast<char*>(&v), sizeof v))
    throw std::runtime_error("rig restart file truncated");
  return v;
}
void put_doubles(std::ostream& out, const std::vector<double>& v)
{
  put<std::uint64_t>(out, v.size());
  out.write(reinterpret_cast<const char*>(v.data()),
            static_cast<std::streamsize>(v.size() * sizeof(double)));
}
std::vector<double> get_doubles(std::istream& in)
{
  std::vector<double> v(get<std::uint64_t>(in));
  if (!in.read(reinterpret_cast<char*>(v.data()),
               static_cast<std::streamsize>(v.size() * sizeof(double))))
    throw std::runtime_error("rig restart file truncated");
  return v;
}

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

void RigSimulation::start_motion()
{
  add_sensors();
  left_ = std::make_unique<SideKinematics>(s_.geometry, Side::left, *motion_, t_start_);
  right_ = std::make_unique<SideKinematics>(s_.geometry, Side::right, *motion_, t_start_);
  moving_ = true;
}

bool RigSimulation::oscillate()
{
  progress_.set_stage("oscillation");
  const double start = progress_.elapsed_seconds();
  if (!moving_) {
    t_start_ = dem_.time();
    step_start_ = dem_.step_count();
    start_motion();
  }
  const double f = motion_->frequency(), dt = dem_.settings().time_step;
  const long total = std::lround(s_.measurement.cycles / f / dt);
  const long chunk = checkpoint_cycles_ > 0 ? std::lround(checkpoint_cycles_ / f / dt) : total;
  bool finished = true;
  for (long done = dem_.step_count() - step_start_; finished && done < total;) {
    const long next = std::min(total, (done / chunk + 1) * chunk);
    finished = advance(next - done);
    done = dem_.step_count() - step_start_;
    if (finished && done < total && done % chunk == 0 && checkpoint_)
      checkpoint_();
  }
  oscillation_seconds_ = progress_.elapsed_seconds() - start;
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

dem::TimeSeries RigSimulation::pad_series(std::size_t k) const
{
  dem::TimeSeries s = pads_.at(k).sensor->pressure();
  if (k < prior_pads_.size()) {
    const dem::TimeSeries& p = prior_pads_[k];
    s.time.insert(s.time.begin(), p.time.begin(), p.time.end());
    s.value.insert(s.value.begin(), p.value.begin(), p.value.end());
  }
  return s;
}

std::vector<double> RigSimulation::profile_pressure(Side side, std::size_t w) const
{
  const dem::LoadProfile& l = *profiles_[static_cast<int>(side)];
  const Accumulated& prior = prior_profiles_[static_cast<int>(side)][w];
  if (prior.time == 0.0)
    return l.pressure(w);
  const double area = l.settings().bin_width * l.settings().lateral_width;
  const double t = l.accumulated_time(w);
  std::vector<double> p = l.pressure(w);
  for (std::size_t b = 0; b < p.size(); ++b)
    p[b] = (prior.force_time.at(b) + p[b] * t * area) / ((prior.time + t) * area);
  return p;
}

void RigSimulation::write_restart(std::ostream& out)
{
  out.write(restart_magic, sizeof restart_magic);
  put<std::uint8_t>(out, moving_ ? 1 : 0);
  put(out, t_start_);
  put<std::int64_t>(out, step_start_);
  put<std::uint64_t>(out, fill_.generated);
  put<std::uint64_t>(out, fill_.removed_by_shaping);
  put<std::uint64_t>(out, fill_.lost);
  put<std::uint64_t>(out, fill_.particles);
  put(out, fill_.mass);
  put(out, fill_.bulk_density);
  put(out, fill_.kinetic_energy);
  put<std::uint64_t>(out, pads_.size());
  for (std::size_t k = 0; k < pads_.size(); ++k) {
    const dem::TimeSeries s = pad_series(k);
    put_doubles(out, s.time);
    put_doubles(out, s.value);
  }
  for (Side side : both_sides)
    for (std::size_t w = 0; w < 2; ++w) {
      if (!moving_) {
        put(out, 0.0);
        put_doubles(out, {});
        continue;
      }
      const dem::LoadProfile& l = *profiles_[static_cast<int>(side)];
      const Accumulated& prior = prior_profiles_[static_cast<int>(side)][w];
      const double area = l.settings().bin_width * l.settings().lateral_width;
      const double t = l.accumulated_time(w);
      std::vector<double> force_time = l.pressure(w);
      for (std::size_t b = 0; b < force_time.size(); ++b)
        force_time[b] =
            force_time[b] * t * area + (prior.time > 0.0 ? prior.force_time.at(b) : 0.0);
      put(out, prior.time + t);
      put_doubles(out, force_time);
    }
  dem::write_restart(dem_, out);
}

void RigSimulation::read_restart(std::istream& in)
{
  char head[sizeof restart_magic];
  if (!in.read(head, sizeof head) || std::string(head, sizeof head - 1) != restart_magic)
    throw std::runtime_error("not a beltsim rig restart file");
  if (moving_ || dem_.particles().n_owned() > 0)
    throw std::logic_error("rig restart: read into a fresh rig only");
  if (get<std::uint8_t>(in) == 0)
    throw std::runtime_error("rig restart: the file was written during the fill, which cannot be "
                             "continued; rerun the case");
  t_start_ = get<double>(in);
  step_start_ = get<std::int64_t>(in);
  fill_.generated = get<std::uint64_t>(in);
  fill_.removed_by_shaping = get<std::uint64_t>(in);
  fill_.lost = get<std::uint64_t>(in);
  fill_.particles = get<std::uint64_t>(in);
  fill_.mass = get<double>(in);
  fill_.bulk_density = get<double>(in);
  fill_.kinetic_energy = get<double>(in);
  prior_pads_.resize(get<std::uint64_t>(in));
  for (dem::TimeSeries& s : prior_pads_) {
    s.time = get_doubles(in);
    s.value = get_doubles(in);
  }
  for (auto& side : prior_profiles_)
    for (Accumulated& a : side) {
      a.time = get<double>(in);
      a.force_time = get_doubles(in);
    }
  dem::read_restart(dem_, in);
  start_motion();
  if (prior_pads_.size() != pads_.size())
    throw std::runtime_error("rig restart: the file has another pad layout than the case");
  for (Side side : both_sides)
    for (const Accumulated& a : prior_profiles_[static_cast<int>(side)])
      if (a.force_time.size() != static_cast<std::size_t>(profiles_[0]->settings().n_bins))
        throw std::runtime_error("rig restart: the file has other profile bins than the case");
}

} // namespace beltsim::rig
