#include "coupling/span_simulation.h"

#include "coupling/root_mean_square.h"
#include "dem/system/restart.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <stdexcept>

namespace beltsim::coupling {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Resultant force per measuring bin along the span and per panel: the load measure of the
// convergence test.  Single vertex forces are far noisier than what the belt responds to.
std::vector<Eigen::Vector3d> binned(const std::vector<Eigen::Vector3d>& forces,
                                    const fem::BeltSurface& fe, const trough::TroughSection& top,
                                    std::size_t bins)
{
  std::vector<Eigen::Vector3d> out(3 * bins, Eigen::Vector3d::Zero());
  const std::size_t rows = fe.n_along - 1, cols = fe.n_across;
  const double junction = 0.5 * top.centre_width;
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < cols; ++j) {
      const double y = fe.positions[i * cols + j].y();
      const std::size_t panel = y < -junction ? 0 : (y > junction ? 2 : 1);
      out[3 * (i * bins / rows) + panel] += forces[i * cols + j];
    }
  return out;
}

// A change is judged net of what window noise alone would have made of it.
double net_of_noise(double change, double noise)
{
  return std::sqrt(std::max(0.0, change * change - noise * noise));
}

// The trough on the belt's top face: h/2 above the mid-surface, so its fold lines lie
// (h/2) tan(beta/2) nearer the centre, and the wing reaches as much further up.
trough::TroughSection top_face_section(const SpanSettings& s)
{
  trough::TroughSection t = s.belt.trough;
  const double shift = 0.5 * s.belt.material.thickness * std::tan(0.5 * t.wing_angle);
  t.centre_width -= 2.0 * shift;
  t.wing_length += shift;
  t.length = s.belt.trough.length * s.spans;
  return t;
}

dem::DemSettings span_dem_settings(dem::DemSettings d, const SpanSettings& s)
{
  const trough::TroughSection t = top_face_section(s);
  // Particles over a wing edge fall out of this box and are counted as lost.
  const double y = t.top_half_width() + 0.02;
  d.periodic_x = true;
  d.domain_lower = dem::Vec3(0.0, -y, -0.3);
  d.domain_upper = dem::Vec3(t.length, y, std::max(1.0, 2.0 * s.fill.pour_height));
  return d;
}

// Rank 0's FE surface on every rank (collective): only rank 0 builds the FE belt.  Vertex
// indices travel as doubles, exact far beyond any mesh's size.
fem::BeltSurface shared_surface(fem::BeltSurface s, const dem::DomainDecomposition& ranks)
{
  double sizes[5] = {static_cast<double>(s.n_along), static_cast<double>(s.n_across),
                     static_cast<double>(s.positions.size()),
                     static_cast<double>(s.velocities.size()),
                     static_cast<double>(s.triangles.size())};
  ranks.broadcast(sizes, 0);
  const auto size = [&](int k) { return static_cast<std::size_t>(sizes[k]); };
  std::vector<double> values;
  for (const auto* points : {&s.positions, &s.velocities})
    for (const Eigen::Vector3d& x : *points)
      values.insert(values.end(), {x.x(), x.y(), x.z()});
  for (const auto& t : s.triangles)
    for (std::size_t v : t)
      values.push_back(static_cast<double>(v));
  values.resize(3 * (size(2) + size(3) + size(4)));
  ranks.broadcast(values, 0);
  s.n_along = size(0);
  s.n_across = size(1);
  auto next = values.begin();
  for (auto [points, n] : {std::pair{&s.positions, size(2)}, std::pair{&s.velocities, size(3)}}) {
    points->resize(n);
    for (Eigen::Vector3d& x : *points)
      for (int d = 0; d < 3; ++d)
        x[d] = *next++;
  }
  s.triangles.resize(size(4));
  for (auto& t : s.triangles)
    for (std::size_t& v : t)
      v = static_cast<std::size_t>(*next++);
  return s;
}

} // namespace

SpanSimulation::SpanSimulation(const SpanSettings& s, const dem::DemSettings& dem,
                               const dem::MaterialTable& materials,
                               const dem::SizeDistribution& sizes, std::ostream* progress,
                               const dem::MakeDecomposition& ranks)
    : s_(s), dem_(span_dem_settings(dem, s), materials), sizes_(sizes), top_(top_face_section(s)),
      run_(dem_, progress, "span"), progress_(progress)
{
  if (s_.spans < 1)
    throw std::invalid_argument("span/spans must be at least 1");
  if (ranks)
    dem_.set_decomposition(
        ranks(dem_.settings().domain_lower.x(), dem_.settings().domain_upper.x(), true));
  // The DEM is the material load; the FE adds only the belt's own weight.  The FE is serial and
  // its solves a small share of an iteration: rank 0 alone builds and solves it.
  s_.belt.load = fem::SpanLoad{};
  if (!dem_.distributed() || dem_.decomposition()->rank() == 0) {
    belt_ = std::make_unique<fem::BeltSpan>(s_.belt);
    results_.empty_roll_forces = belt_->roll_forces();
    reference_ = belt_->reference_surface();
  }
  if (dem_.distributed())
    reference_ = shared_surface(std::move(reference_), *dem_.decomposition());
  const double a = s_.belt.trough.length;
  const double row = a / static_cast<double>(reference_.n_along - 1);
  const int overhang =
      static_cast<int>(std::ceil((sizes.max_diameter() + dem_.settings().skin) / row)) + 1;
  wall_ = std::make_unique<BeltWall>(reference_, a, s_.spans, overhang,
                                     -0.5 * s_.belt.material.thickness);
  belt_wall_ = dem_.walls().add_mesh(wall_->mesh(1));
  auto motion = std::make_unique<BeltWaveMotion>(
      *wall_, s_.coupling.frame, PeriodicBeltField(reference_.n_along - 1, reference_.n_across, a));
  motion_ = motion.get();
  dem_.walls().set_motion(belt_wall_, std::move(motion));
  sampler_ = &dem_.add_sensor(std::make_unique<BeltLoadSampler>(
      *wall_, *motion_, belt_wall_, top_, reference_, s_.bins, dem_.settings().gravity));
  std::vector<StressProbe> probes;
  for (trough::Panel wing : trough::both_wings) {
    const Eigen::Vector2d p =
        top_.point_on_wing(wing, s_.probe_height * top_.loaded_wing_length) +
        3.0 * s_.stress_width * trough::TroughSection::inward_normal(wing, top_.wing_angle);
    probes.push_back({p.x(), p.y()});
  }
  stress_ =
      std::make_unique<CoarseGrainedStress>(probes, s_.bins.along, a, s_.spans, s_.stress_width);
  stress_first_ = std::make_unique<CoarseGrainedStress>(*stress_);
  stress_second_ = std::make_unique<CoarseGrainedStress>(*stress_);
}

double SpanSimulation::transit_time() const
{
  return s_.belt.trough.length / s_.belt.operation.speed;
}

long SpanSimulation::window_steps() const
{
  const long block = std::max(1L, s_.stress_sample_steps);
  const double steps = s_.coupling.window_transits * transit_time() / dem_.settings().time_step;
  return std::max(2L, static_cast<long>(std::ceil(steps / (2.0 * block)))) * block * 2;
}

bool SpanSimulation::fill()
{
  run_.set_stage("fill");
  results_.fill = trough::fill_trough(dem_, top_, sizes_, 0, s_.fill,
                                      [this](long steps) { return run_.advance(steps); });
  return !run_.interrupted();
}

const fem::BeltSpan& SpanSimulation::belt() const
{
  if (!belt_)
    throw std::logic_error("SpanSimulation::belt: the FE belt is rank 0's");
  return *belt_;
}

PeriodicBeltField SpanSimulation::solve(const fem::BeltLoads& loads)
{
  const double a = s_.belt.trough.length;
  PeriodicBeltField u(reference_.n_along - 1, reference_.n_across, a);
  if (belt_) {
    belt_->solve(loads);
    u = PeriodicBeltField::from_surfaces(belt_->surface(), reference_, a);
  }
  if (dem_.distributed()) {
    std::vector<double> values = u.flat();
    share(values);
    u.set_flat(values);
  }
  return u;
}

void SpanSimulation::share(std::vector<double>& values) const
{
  if (dem_.distributed())
    dem_.decomposition()->broadcast(values, 0);
}

bool SpanSimulation::run_window(Window& w)
{
  const long steps = window_steps(), block = std::max(1L, s_.stress_sample_steps);
  const bool staggered = s_.coupling.mode == CouplingMode::staggered;
  const long chunk = std::max(block, (s_.coupling.stagger_steps / block) * block);
  const auto t0 = std::chrono::steady_clock::now();
  double fe = 0.0;
  sampler_->reset();
  stress_first_->reset();
  stress_second_->reset();
  BeltLoadWindow chunk_start = sampler_->window();
  for (long done = 0; done < steps; done += block) {
    if (!run_.advance(block - 1))
      return false;
    dem_.keep_pair_forces(true);
    const bool ok = run_.advance(1);
    dem_.keep_pair_forces(false);
    if (!ok)
      return false;
    (done < steps / 2 ? *stress_first_ : *stress_second_).sample(dem_, *motion_);
    if (done + block == steps / 2)
      w.first_half = sampler_->window();
    if (staggered && (done + block) % chunk == 0) {
      // Quasi-static FE solve under the loads of the last chunk, blended in over the next.
      const BeltLoadWindow now = sampler_->window();
      const BeltLoadWindow last = chunk_start.duration > 0.0 ? remainder(now, chunk_start) : now;
      chunk_start = now;
      const auto t_fe = std::chrono::steady_clock::now();
      PeriodicBeltField u = solve(last.loads);
      const PeriodicBeltField current = motion_->shape(dem_.time());
      motion_->blend_to(dem_.time(), chunk * dem_.settings().time_step,
                        current.blended(u, s_.coupling.relaxation));
      fe += seconds_since(t_fe);
    }
  }
  w.whole = sampler_->window();
  w.second_half = remainder(w.whole, w.first_half);
  stress_first_->sum_over_ranks(dem_);
  stress_second_->sum_over_ranks(dem_);
  stress_->reset();
  stress_->merge(*stress_first_);
  stress_->merge(*stress_second_);
  w.dem_seconds = seconds_since(t0) - fe;
  results_.fe_seconds += fe;
  return true;
}

void SpanSimulation::measure(const Window& w)
{
  SpanProfiles& p = results_.profiles;
  const std::size_t n = s_.bins.along, m = sampler_->across_bins();
  const int spans = s_.spans;
  const double a = s_.belt.trough.length, ds = s_.bins.across_width;
  p.x.resize(n);
  for (std::size_t b = 0; b < n; ++b)
    p.x[b] = (b + 0.5) * a / static_cast<double>(n);
  p.pressure_across.resize(m);
  for (std::size_t k = 0; k < m; ++k)
    p.pressure_across[k] = (k + 0.5) * ds;
  // The wing maps run over the bins of every span; a profile is the mean over the spans.
  const auto fold = [&](const std::vector<double>& map) {
    std::vector<double> mean(n * m, 0.0);
    for (std::size_t k = 0; k < map.size(); ++k)
      mean[k % (n * m)] += map[k] / spans;
    return mean;
  };
  // Mean of the bins whose centres lie in [lo, hi) up the wing.
  const auto band = [&](const std::vector<double>& map, std::size_t b, double lo, double hi) {
    double sum = 0.0;
    int count = 0;
    for (std::size_t k = 0; k < m; ++k)
      if (p.pressure_across[k] >= lo && p.pressure_across[k] < hi) {
        sum += map[b * m + k];
        ++count;
      }
    return count > 0 ? sum / count : 0.0;
  };
  const double loaded = top_.loaded_wing_length;
  p.span_wing_pressure.assign(static_cast<std::size_t>(spans), {});
  p.span_lateral_ratio.assign(static_cast<std::size_t>(spans), {});
  for (int s = 0; s < 2; ++s) {
    const std::size_t wing = static_cast<std::size_t>(s);
    p.wing_pressure_map[s] = fold(w.whole.wing_pressure[s]);
    p.wing_pressure[s].resize(n);
    p.bottom_pad[s].resize(n);
    p.top_pad[s].resize(n);
    p.lateral_ratio[s].resize(n);
    for (std::size_t b = 0; b < n; ++b) {
      p.wing_pressure[s][b] = band(p.wing_pressure_map[s], b, 0.0, loaded);
      p.bottom_pad[s][b] =
          band(p.wing_pressure_map[s], b, s_.bottom_pad, s_.bottom_pad + s_.pad_length);
      p.top_pad[s][b] = band(p.wing_pressure_map[s], b, s_.top_pad, s_.top_pad + s_.pad_length);
      p.lateral_ratio[s][b] = stress_->lateral_ratio(wing, b);
    }
    for (int k = 0; k < spans; ++k) {
      auto& pressure = p.span_wing_pressure[static_cast<std::size_t>(k)][s];
      auto& ratio = p.span_lateral_ratio[static_cast<std::size_t>(k)][s];
      for (std::size_t b = 0; b < n; ++b) {
        pressure.push_back(band(w.whole.wing_pressure[s], k * n + b, 0.0, loaded));
        ratio.push_back(stress_->lateral_ratio(wing, b, k));
      }
    }
  }
  p.rigid_lateral_ratio = rigid_k_;
  // Pooled over the bins: the standard error of one bin's window mean, half the rms difference
  // of its two half-window means; of the spans' mean, and of one span.
  for (int sw = 0; sw < 2; ++sw) {
    const std::size_t wing = static_cast<std::size_t>(sw);
    const std::vector<double> first = fold(w.first_half.wing_pressure[sw]);
    const std::vector<double> second = fold(w.second_half.wing_pressure[sw]);
    double dp = 0.0, dk = 0.0, dp_span = 0.0, dk_span = 0.0;
    for (std::size_t b = 0; b < n; ++b) {
      dp += std::pow(band(first, b, 0.0, loaded) - band(second, b, 0.0, loaded), 2);
      dk += std::pow(stress_first_->lateral_ratio(wing, b) - stress_second_->lateral_ratio(wing, b),
                     2);
      for (int k = 0; k < spans; ++k) {
        const std::size_t bk = k * n + b;
        dp_span += std::pow(band(w.first_half.wing_pressure[sw], bk, 0.0, loaded) -
                                band(w.second_half.wing_pressure[sw], bk, 0.0, loaded),
                            2);
        dk_span += std::pow(stress_first_->lateral_ratio(wing, b, k) -
                                stress_second_->lateral_ratio(wing, b, k),
                            2);
      }
    }
    const double bins = static_cast<double>(n);
    p.wing_pressure_error[sw] = 0.5 * std::sqrt(dp / bins);
    p.lateral_ratio_error[sw] = 0.5 * std::sqrt(dk / bins);
    p.span_wing_pressure_error[sw] = 0.5 * std::sqrt(dp_span / (bins * spans));
    p.span_lateral_ratio_error[sw] = 0.5 * std::sqrt(dk_span / (bins * spans));
  }

  // Powers over the box, divided by v and shared among its spans.
  const double v = s_.belt.operation.speed * spans;
  const PeriodicBeltField shape = motion_->shape(dem_.time());
  // Momentum: the material's load against the belt's direction of motion along the sag (the
  // loads are already the spans' mean).
  const std::size_t cols = reference_.n_across;
  const auto momentum = [&](const BeltLoadWindow& lw) {
    double sum = 0.0;
    for (std::size_t i = 0; i < shape.rows(); ++i)
      for (std::size_t j = 0; j < cols; ++j) {
        const double x = i * shape.row_spacing();
        const Eigen::Vector3d t =
            (Eigen::Vector3d::UnitX() + shape.x_derivative(x, j)).normalized();
        sum -= lw.loads.forces[i * cols + j].dot(t);
      }
    return sum;
  };
  // Half the difference of the halves' means: the standard error of the window's mean.
  const auto error = [](double first, double second) { return 0.5 * std::abs(first - second); };
  results_.flexure_energy_error = error(w.first_half.belt_power, w.second_half.belt_power) / v;
  results_.dissipation_error = error(w.first_half.absorbed_power, w.second_half.absorbed_power) / v;
  results_.flexure_momentum_error = error(momentum(w.first_half), momentum(w.second_half));
  results_.flexure_momentum = momentum(w.whole);
  results_.flexure_energy = w.whole.belt_power / v;
  results_.dissipation = w.whole.absorbed_power / v;
  results_.gravity_work = w.whole.gravity_power / v;
  results_.net_longitudinal_force = w.whole.belt_force.x();
  results_.belt_vertical_load = -w.whole.belt_force.z();
  const dem::ParticleStore& particles = dem_.particles();
  double mass = 0.0;
  for (std::size_t i = 0; i < particles.n_owned(); ++i)
    mass += particles.mass[i];
  results_.material_weight = dem_.sum_over_ranks(mass) * -dem_.settings().gravity.z();
}

bool SpanSimulation::iterate(const Window& w)
{
  const CouplingSettings& c = s_.coupling;
  const bool coupled = c.mode != CouplingMode::rigid;
  const int k = next_iteration_++;
  // A staggered window ran on a shape that followed the FE through it: judge its end.
  if (c.mode == CouplingMode::staggered)
    current_ = motion_->shape(dem_.time());
  IterationRecord rec;
  rec.iteration = k;
  rec.dem_seconds = w.dem_seconds;
  rec.midspan_sag = -current_.value(0.5 * s_.belt.trough.length, reference_.n_across / 2).z();
  if (k == 1) // the first window runs on the idler shape: the rigid control's K
    for (std::size_t sw = 0; sw < 2; ++sw) {
      double sum = 0.0;
      for (std::size_t b = 0; b < s_.bins.along; ++b)
        sum += stress_->lateral_ratio(sw, b);
      rigid_k_[sw] = sum / static_cast<double>(s_.bins.along);
    }
  measure(w);
  results_.iterations = k;
  const auto bin_loads = [&](const BeltLoadWindow& lw) {
    return binned(lw.loads.forces, reference_, top_, s_.bins.along);
  };
  const std::vector<Eigen::Vector3d> loads = bin_loads(w.whole);
  const double load_scale = std::max(rms(loads), 1e-30);
  // The window mean's noise is half the rms difference of its halves; two windows differ by
  // sqrt(2) of it from noise alone.
  rec.load_noise = std::sqrt(2.0) * 0.5 *
                   rms_difference(bin_loads(w.first_half), bin_loads(w.second_half)) / load_scale;
  rec.load_change = last_loads_.empty() ? 1.0 : rms_difference(loads, last_loads_) / load_scale;
  last_loads_ = loads;
  bool converged = k > 1 && net_of_noise(rec.load_change, rec.load_noise) < c.tolerance;
  if (coupled) {
    const auto t_fe = std::chrono::steady_clock::now();
    const PeriodicBeltField u1 = solve(w.first_half.loads), u2 = solve(w.second_half.loads);
    const PeriodicBeltField u = solve(w.whole.loads);
    rec.fe_seconds = seconds_since(t_fe);
    results_.fe_seconds += rec.fe_seconds;
    const double scale = std::max(u.rms(), 1e-30);
    rec.displacement_change = u.rms_difference(current_) / scale;
    rec.displacement_noise = std::sqrt(2.0) * 0.5 * u1.rms_difference(u2) / scale;
    converged =
        converged && net_of_noise(rec.displacement_change, rec.displacement_noise) < c.tolerance;
    if (c.mode == CouplingMode::staggered) {
      rec.relaxation = c.relaxation;
    } else if (!converged) {
      std::vector<double> r = u.flat(), x = current_.flat();
      for (std::size_t i = 0; i < r.size(); ++i)
        r[i] -= x[i];
      current_.set_flat(aitken_->step(x, r));
      rec.relaxation = aitken_->factor();
    }
  }
  if (dem_.distributed()) {
    // Every rank acts on rank 0's verdict and shape: the loads it judged are sums over the
    // ranks, which MPI does not promise to round alike on every rank.
    std::vector<double> verdict = current_.flat();
    verdict.push_back(converged ? 1.0 : 0.0);
    share(verdict);
    converged = verdict.back() > 0.5;
    verdict.pop_back();
    current_.set_flat(verdict);
  }
  results_.history.push_back(rec);
  char line[256];
  std::snprintf(line, sizeof line,
                "span: iteration %d: displacement %.4f (noise %.4f), load %.4f (noise %.4f), "
                "relaxation %.3f, mid-span sag %.3f mm, DEM %.1f s, FE %.2f s\n",
                k, rec.displacement_change, rec.displacement_noise, rec.load_change, rec.load_noise,
                rec.relaxation, rec.midspan_sag * 1e3, rec.dem_seconds, rec.fe_seconds);
  if (progress_)
    *progress_ << line << std::flush;
  return converged;
}

bool SpanSimulation::run()
{
  const auto t_start = std::chrono::steady_clock::now();
  const CouplingSettings& c = s_.coupling;
  if (!iterating_) {
    if (!fill())
      return false;
    removed_after_fill_ = dem_.totals_over_ranks().removed;
    // Ramp the belt up to speed, then let the flow over the idlers settle for half a transit.
    const double ramp = s_.speed_ramp_time + 0.5 * transit_time();
    run_.set_stage("speed ramp", std::lround(ramp / dem_.settings().time_step));
    motion_->ramp_speed(dem_.time(), s_.speed_ramp_time, s_.belt.operation.speed);
    if (!run_.advance_to(dem_.time() + ramp))
      return false;
    current_ = motion_->shape(dem_.time());
    aitken_ = std::make_unique<AitkenRelaxation>(c.relaxation);
    iterating_ = true;
  }
  bool interrupted = false;
  while (next_iteration_ <= c.max_iterations) {
    // The shape the last iteration solved blends in before the next window, also when that
    // window is a continuation's first (the restart file says whether it is still to come).
    if (shape_pending_) {
      run_.set_stage("blend " + std::to_string(next_iteration_ - 1),
                     std::lround(c.ramp_time / dem_.settings().time_step));
      motion_->blend_to(dem_.time(), c.ramp_time, current_);
      const auto t_blend = std::chrono::steady_clock::now();
      if (!run_.advance_to(dem_.time() + c.ramp_time)) {
        interrupted = true;
        break;
      }
      results_.dem_seconds += seconds_since(t_blend);
      shape_pending_ = false;
    }
    run_.set_stage("iteration " + std::to_string(next_iteration_), window_steps());
    Window w;
    if (!run_window(w)) {
      interrupted = true;
      break;
    }
    const bool converged = iterate(w);
    shape_pending_ = c.mode == CouplingMode::steady && !converged;
    if (checkpoint_)
      checkpoint_();
    if (converged) {
      results_.converged = true;
      break;
    }
  }
  if (belt_) { // the FE's own results: for the outputs, which rank 0 writes
    if (c.mode != CouplingMode::rigid)
      results_.roll_forces = belt_->roll_forces();
    const fem::BeltProfiles fe = belt_->profiles(4 * static_cast<unsigned int>(s_.bins.along) + 1);
    results_.profiles.belt_x = fe.x;
    results_.profiles.centre_sag = fe.centre_sag;
    results_.profiles.wing_rotation = fe.wing_rotation;
    if (c.mode == CouplingMode::rigid) { // the belt kept its idler shape
      std::fill(results_.profiles.centre_sag.begin(), results_.profiles.centre_sag.end(), 0.0);
      std::fill(results_.profiles.wing_rotation.begin(), results_.profiles.wing_rotation.end(),
                0.0);
    }
  }
  results_.particles_lost = dem_.totals_over_ranks().removed - removed_after_fill_;
  for (const IterationRecord& r : results_.history)
    results_.dem_seconds += r.dem_seconds;
  results_.coupling_seconds += seconds_since(t_start);
  return !interrupted;
}

namespace {

constexpr const char* restart_magic = "beltsim span restart 3";

} // namespace

void SpanSimulation::write_restart(std::ostream& stream)
{
  // A continued run starts its window afresh (run_window resets the sampler), so the file keeps
  // the sampler empty: then it is the same on every rank, where a window's unsummed part is not.
  sampler_->reset();
  dem::OutputArchive out(stream);
  out.put_tag(restart_magic);
  out.put<std::uint8_t>(iterating_ ? 1 : 0);
  out.put<std::int32_t>(next_iteration_);
  out.put<std::uint8_t>(shape_pending_ ? 1 : 0);
  out.put<std::uint64_t>(removed_after_fill_);
  trough::write_fill_report(out, results_.fill);
  for (double v : {rigid_k_[0], rigid_k_[1], results_.fe_seconds, results_.coupling_seconds})
    out.put(v);
  out.put_vector(current_.rows() > 0 ? current_.flat() : std::vector<double>{});
  out.put_vector(last_loads_);
  out.put(aitken_ ? aitken_->factor() : s_.coupling.relaxation);
  out.put_vector(aitken_ ? aitken_->last_residual() : std::vector<double>{});
  out.put<std::uint64_t>(results_.history.size());
  for (const IterationRecord& r : results_.history) {
    out.put<std::int32_t>(r.iteration);
    for (double v : {r.displacement_change, r.load_change, r.displacement_noise, r.load_noise,
                     r.relaxation, r.midspan_sag, r.dem_seconds, r.fe_seconds})
      out.put(v);
  }
  dem::write_restart(dem_, stream);
}

void SpanSimulation::read_restart(std::istream& stream)
{
  dem::InputArchive in(stream);
  try {
    in.expect_tag(restart_magic);
  } catch (const std::runtime_error&) {
    throw std::runtime_error("not a beltsim span restart file (or one of an older version)");
  }
  if (iterating_ || dem_.particles().n_owned() > 0)
    throw std::logic_error("span restart: read into a fresh span only");
  if (in.get<std::uint8_t>() == 0)
    throw std::runtime_error("span restart: the file was written before the coupling iterations "
                             "(fill or speed ramp), which cannot be continued; rerun the case");
  next_iteration_ = in.get<std::int32_t>();
  shape_pending_ = in.get<std::uint8_t>() != 0;
  removed_after_fill_ = in.get<std::uint64_t>();
  results_.fill = trough::read_fill_report(in);
  for (double* v : {&rigid_k_[0], &rigid_k_[1], &results_.fe_seconds, &results_.coupling_seconds})
    *v = in.get<double>();
  current_ = motion_->shape(0.0);
  current_.set_flat(in.get_vector<double>());
  last_loads_ = in.get_vector<Eigen::Vector3d>();
  const double omega = in.get<double>();
  aitken_ = std::make_unique<AitkenRelaxation>(s_.coupling.relaxation);
  aitken_->restore(omega, in.get_vector<double>());
  results_.history.resize(in.get<std::uint64_t>());
  for (IterationRecord& r : results_.history) {
    r.iteration = in.get<std::int32_t>();
    for (double* v : {&r.displacement_change, &r.load_change, &r.displacement_noise, &r.load_noise,
                      &r.relaxation, &r.midspan_sag, &r.dem_seconds, &r.fe_seconds})
      *v = in.get<double>();
  }
  results_.iterations = next_iteration_ - 1;
  // The FE keeps no state between iterations: the next window's loads get a fresh solve.
  dem::read_restart(dem_, stream);
  iterating_ = true;
}

} // namespace beltsim::coupling
