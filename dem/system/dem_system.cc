#include "dem/system/dem_system.h"

#include "dem/core/parallel.h"
#include "dem/system/interrupt.h"
#include "dem/system/velocity_verlet.h"

#include <cmath>
#include <ostream>
#include <stdexcept>

namespace beltsim::dem {

DemSystem::DemSystem(const DemSettings& settings, const MaterialTable& materials)
    : s_(settings), materials_(materials), model_(make_contact_model(settings.contact_model)),
      rolling_(make_rolling_resistance(settings.rolling_model)), coefficients_(*model_, materials_)
{
  if (!(s_.time_step > 0.0) || !(s_.skin > 0.0))
    throw std::invalid_argument("DemSystem: time step and skin must be positive");
}

std::int64_t DemSystem::add_particle(const Vec3& x, double radius, int material)
{
  if (material < 0 || material >= materials_.size())
    throw std::out_of_range("DemSystem::add_particle: unknown material");
  if (distributed() && !domain_->owns(x))
    return next_id_++; // another rank's
  begin_particle_edit();
  p_.add(next_id_, x, radius, materials_.material(material).density, material);
  return next_id_++;
}

void DemSystem::remove_particles(const std::vector<char>& keep)
{
  if (keep.size() != p_.n_owned())
    throw std::invalid_argument("DemSystem::remove_particles: one flag per owned particle");
  begin_particle_edit();
  p_.keep(keep);
}

void DemSystem::set_decomposition(std::unique_ptr<DomainDecomposition> d)
{
  begin_particle_edit();
  domain_ = std::move(d);
  if (!distributed())
    return;
  InterruptGuard::require_agreement();
  std::vector<char> keep(p_.n_owned());
  for (std::size_t i = 0; i < keep.size(); ++i)
    keep[i] = domain_->owns(p_.x[i]);
  p_.keep(keep);
}

void DemSystem::begin_particle_edit()
{
  // The list's indices are valid until the first edit after a rebuild.
  if (!rebuild_requested_)
    list_.set_pending_history(list_.touching_entries(p_));
  p_.clear_ghosts();
  rebuild_requested_ = true;
}

WallLoads& DemSystem::wall_loads(int wall)
{
  const TriangleMesh& mesh = walls_.mesh(wall);
  if (loads_.size() < static_cast<std::size_t>(walls_.size()))
    loads_.resize(walls_.size());
  if (!loads_[wall])
    loads_[wall] = std::make_unique<WallLoads>(mesh.n_triangles(), mesh.n_vertices());
  return *loads_[wall];
}

TimeStepCheck DemSystem::check_time_step() const
{
  return dem::check_time_step(s_.time_step, s_.max_time_step_fraction, *model_, materials_,
                              coefficients_, p_);
}

void DemSystem::restore_clock(double time, long steps, long steps_since_sort, std::size_t removed,
                              std::int64_t next_id)
{
  time_ = time;
  steps_ = steps;
  steps_since_sort_ = steps_since_sort;
  removed_ = removed;
  next_id_ = next_id;
  prepared_ = true; // forces were restored with the particles
  rebuild_requested_ = true;
}

void DemSystem::prepare()
{
  // Forces at t0, so that the first half kick of velocity Verlet has them.
  check_time_step();
  update_walls();
  update_neighbours();
  compute_contact_forces();
  apply_wall_forces();
  apply_body_forces();
  prepared_ = true;
}

void DemSystem::step()
{
  if (!prepared_)
    prepare();
  advance_positions();
  time_ += s_.time_step;
  update_walls();
  update_neighbours();
  compute_contact_forces();
  apply_wall_forces();
  integrate(); // adds the body forces first
  record_sensors();
  ++steps_;
  if (steps_since_sort_ >= 0)
    ++steps_since_sort_;
}

void DemSystem::run(long n)
{
  for (long k = 0; k < n; ++k)
    step();
}

void DemSystem::advance_positions()
{
  velocity_verlet_first_half(p_, s_.time_step, s_.integrate_rotation);
}

void DemSystem::update_walls()
{
  walls_.place_meshes(time_, s_.time_step, wall_contacts_);
}

void DemSystem::update_neighbours()
{
  const double particle_move = list_.max_displacement(p_);
  // A pair can close the skin from both sides, a particle and a wall likewise.
  bool rebuild = rebuild_requested_ || !walls_.candidates_current() ||
                 2.0 * particle_move > s_.skin ||
                 particle_move + walls_.max_displacement() > s_.skin;
  if (distributed()) {
    // All ranks rebuild together (the maximum of this flag over the ranks is the criterion on
    // the largest displacement of all), or a halo would list particles that have moved on.
    // The same reduction agrees on a stop that any rank's Ctrl-C asked for (interrupt.h).
    double any[2] = {rebuild ? 1.0 : 0.0, InterruptGuard::signalled() ? 1.0 : 0.0};
    domain_->max(any);
    rebuild = any[0] > 0.0;
    if (any[1] > 0.0)
      InterruptGuard::agree();
  }
  if (rebuild) {
    rebuild_neighbours();
    return;
  }
  p_.update_ghosts();
  if (distributed())
    domain_->update_halo(p_);
}

void DemSystem::rebuild_neighbours()
{
  list_.capture_history(p_);
  p_.clear_ghosts();
  wrap_and_remove_lost();
  if (distributed()) {
    std::vector<VerletList::Entry> history = list_.take_history();
    domain_->migrate(p_, history);
    list_.return_history(std::move(history));
  }

  if (s_.sort_interval > 0 && (steps_since_sort_ < 0 || steps_since_sort_ >= s_.sort_interval)) {
    // Cell order: particles that interact sit close in memory.
    LinkedCells cells;
    cells.build(p_.x, p_.n_owned(), std::max(2.0 * largest_radius() + s_.skin, 1e-12));
    p_.permute(cells.members());
    steps_since_sort_ = 0;
  }

  if (distributed()) {
    double r_max = largest_radius();
    domain_->max({&r_max, 1});
    domain_->build_halo(p_, 2.0 * r_max + s_.skin);
  } else if (s_.periodic_x) {
    add_periodic_images();
  }

  list_.build(p_, s_.skin);
  walls_.rebuild_candidates(p_, list_.cells(), s_.skin);
  rebuild_requested_ = false;
  ++rebuilds_;
}

void DemSystem::wrap_and_remove_lost()
{
  const double lo = s_.domain_lower.x(), period = s_.domain_upper.x() - lo;
  std::vector<char> keep(p_.n_owned(), 1);
  std::size_t lost = 0;
  for (std::size_t i = 0; i < p_.n_owned(); ++i) {
    Vec3& x = p_.x[i];
    if (s_.periodic_x)
      x.x() -= period * std::floor((x.x() - lo) / period);
    for (int d = s_.periodic_x ? 1 : 0; d < 3; ++d)
      if (!(x[d] >= s_.domain_lower[d] && x[d] <= s_.domain_upper[d])) {
        keep[i] = 0;
        ++lost;
        break;
      }
  }
  if (lost > 0) {
    p_.keep(keep);
    removed_ += lost;
  }
}

void DemSystem::add_periodic_images()
{
  const double lo = s_.domain_lower.x(), hi = s_.domain_upper.x(), period = hi - lo;
  const double margin = 2.0 * largest_radius() + s_.skin;
  if (period < 2.0 * margin)
    throw std::runtime_error("periodic length must exceed twice the neighbour cutoff");
  const std::size_t n = p_.n_owned();
  for (std::size_t i = 0; i < n; ++i) {
    if (p_.x[i].x() < lo + margin)
      p_.add_ghost(i, Vec3(period, 0.0, 0.0));
    if (p_.x[i].x() >= hi - margin)
      p_.add_ghost(i, Vec3(-period, 0.0, 0.0));
  }
}

double DemSystem::largest_radius() const
{
  double r_max = 0.0;
  for (double r : p_.radius)
    r_max = std::max(r_max, r);
  return r_max;
}

void DemSystem::compute_contact_forces()
{
  const PairContactTotals pairs =
      compute_particle_contacts(law(), p_, list_, s_.time_step, contact_work_);
  pair_contacts_ = pairs.touching;
  contact_power_ = pairs.power;
  p_.fold_ghost_forces();
  if (distributed())
    domain_->fold_halo_forces(p_);
}

void DemSystem::apply_wall_forces()
{
  const WallContactCount count =
      apply_wall_contacts(law(), walls_, p_, s_.time_step, wall_contacts_, wall_partition_);
  wall_contact_count_ = count.contacts;
  wall_contacts_dropped_ += count.particles_over_limit;
  wall_contacts_.for_each([&](const WallContactRecord& r) { contact_power_ += r.power; });
  if (loads_.empty())
    return;
  for (auto& l : loads_)
    if (l)
      l->begin_step();
  wall_contacts_.for_each([&](const WallContactRecord& r) {
    if (static_cast<std::size_t>(r.wall) < loads_.size() && loads_[r.wall])
      loads_[r.wall]->add(walls_.mesh(r.wall), r.triangle, r.bary, -r.force);
  });
  for (auto& l : loads_)
    if (l) {
      const double published = l->averaged_window_end();
      l->end_step(time_, s_.time_step);
      if (distributed() && l->averaged_window_end() != published)
        l->sum_averages(*domain_);
    }
}

void DemSystem::apply_body_forces()
{
  const std::size_t n = p_.n_owned();
#pragma omp parallel for schedule(static) num_threads(threads_for(n))
  for (std::size_t i = 0; i < n; ++i)
    p_.force[i] += p_.mass[i] * s_.gravity;
}

void DemSystem::integrate()
{
  velocity_verlet_second_half(p_, s_.time_step, s_.integrate_rotation, s_.gravity);
}

void DemSystem::record_sensors()
{
  if (sensors_.empty())
    return;
  const SensorContext c = sensor_context();
  for (auto& s : sensors_)
    s->record(c);
}

SensorContext DemSystem::sensor_context() const
{
  return {time_,
          s_.time_step,
          p_,
          walls_,
          wall_contacts_,
          pair_contacts_,
          wall_contact_count_,
          contact_power_,
          distributed() ? domain_.get() : nullptr};
}

double DemSystem::kinetic_energy() const
{
  double e = 0.0;
  for (std::size_t i = 0; i < p_.n_owned(); ++i)
    e += 0.5 * p_.mass[i] * p_.v[i].squaredNorm() + 0.5 * p_.inertia[i] * p_.omega[i].squaredNorm();
  return sum_over_ranks(e);
}

double DemSystem::elastic_energy() const
{
  double e = particle_contact_energy(law(), p_, list_);
  wall_contacts_.for_each([&](const WallContactRecord& r) {
    e += model_->elastic_energy(coefficients_(p_.material[r.particle], walls_.material(r.wall)),
                                r.overlap, p_.radius[r.particle]);
  });
  return sum_over_ranks(e);
}

double DemSystem::sum_over_ranks(double local) const
{
  sum_over_ranks({&local, 1});
  return local;
}

void DemSystem::sum_over_ranks(std::span<double> values) const
{
  if (distributed())
    domain_->sum(values);
}

DemSystem::Totals DemSystem::totals_over_ranks() const
{
  double n[5] = {static_cast<double>(p_.n_owned()), static_cast<double>(p_.n_ghosts()),
                 static_cast<double>(pair_contacts_), static_cast<double>(wall_contact_count_),
                 static_cast<double>(removed_)};
  if (distributed())
    domain_->sum(n);
  const auto count = [](double v) { return static_cast<std::size_t>(v); };
  return {count(n[0]), count(n[1]), count(n[2]), count(n[3]), count(n[4])};
}

} // namespace beltsim::dem
