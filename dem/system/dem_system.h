#pragma once

#include "dem/materials/material_table.h"
#include "dem/neighbour/verlet_list.h"
#include "dem/sensors/sensor.h"
#include "dem/system/coefficient_table.h"
#include "dem/system/dem_settings.h"
#include "dem/system/domain_decomposition.h"
#include "dem/system/force_buffers.h"
#include "dem/system/particle_contacts.h"
#include "dem/system/time_step_check.h"
#include "dem/system/wall_contacts.h"
#include "dem/walls/wall_loads.h"
#include "dem/walls/wall_set.h"

#include <iosfwd>
#include <memory>
#include <span>
#include <vector>

namespace beltsim::dem {

// A DEM scene: particles, walls, sensors and the time loop.
//
//   DemSystem dem(settings, materials);
//   dem.add_particle(x, r, material);  dem.walls().add_mesh(...);  dem.add_sensor(...);
//   dem.step();  (or a RunControl for progress, Ctrl-C and checkpoints, run_control.h)
class DemSystem
{
public:
  DemSystem(const DemSettings& settings, const MaterialTable& materials);

  // Adds an owned particle at rest (density from its material); returns its global id.  Under a
  // decomposition every rank adds the same particles and keeps those in its part of the domain.
  std::int64_t add_particle(const Vec3& x, double radius, int material);
  // Splits the particles over processes from now on; each rank keeps the particles it owns.
  // Serial without one, and with one of a single rank.
  void set_decomposition(std::unique_ptr<DomainDecomposition> d);
  const DomainDecomposition* decomposition() const { return domain_.get(); }
  DomainDecomposition* decomposition() { return domain_.get(); }
  // True when the particles are spread over more than one rank.
  bool distributed() const { return domain_ && domain_->ranks() > 1; }
  // Removes the owned particles whose flag is false (e.g. those above a target fill surface),
  // keeping the contact history of the others.  Not counted as lost.
  void remove_particles(const std::vector<char>& keep);
  ParticleStore& particles() { return p_; }
  const ParticleStore& particles() const { return p_; }
  WallSet& walls() { return walls_; }
  const WallSet& walls() const { return walls_; }
  // Loads on mesh wall `wall` (created on first use).
  WallLoads& wall_loads(int wall);
  template <class S>
  S& add_sensor(std::unique_ptr<S> s)
  {
    S& ref = *s;
    sensors_.push_back(std::move(s));
    return ref;
  }
  const std::vector<std::unique_ptr<Sensor>>& sensors() const { return sensors_; }

  // Checks the time step (throws if too large); done automatically before the first step.
  TimeStepCheck check_time_step() const;
  // Advances by one time step: positions, walls placed at the new time level, neighbours,
  // contact forces, velocities, sensors.
  void step();
  // n steps, silently.
  void run(long n);

  double time() const { return time_; }
  long step_count() const { return steps_; }
  const DemSettings& settings() const { return s_; }
  // Gravity may change during a run, e.g. to tilt a scene after settling.
  void set_gravity(const Vec3& g) { s_.gravity = g; }
  // Counts of this rank (sensors and totals_over_ranks() reduce them).
  std::size_t removed_particles() const { return removed_; }
  std::size_t pair_contacts() const { return pair_contacts_; }
  std::size_t wall_contact_count() const { return wall_contact_count_; }
  // Particle-steps in which a particle touched more walls than it has contact slots
  // (ParticleStore::max_wall_contacts); the extra contacts were left out.  Should stay 0.
  std::size_t wall_contacts_dropped() const { return wall_contacts_dropped_; }
  const WallContactList& wall_contacts() const { return wall_contacts_; }
  // Of the last step, over all particle and wall contacts: sum of F . v_rel + M_r . omega_rel
  // [W].  Its negative is the power the contacts store or dissipate, which an energy balance
  // books contact by contact.
  double contact_power() const { return contact_power_; }
  // From the next step on, keep each touching pair's force (on the pair's first particle) by
  // Verlet list entry: for a coarse-grained stress.  Costs a store per contact.
  void keep_pair_forces(bool on) { contact_work_.keep_pair_forces = on; }
  const std::vector<Vec3>& pair_forces() const { return contact_work_.pair_force; }
  const VerletList& neighbours() const { return list_; }
  // Translational and rotational, of all particles (collective under a decomposition).
  double kinetic_energy() const;
  // Elastic energy stored in all particle and wall contacts (collective likewise).
  double elastic_energy() const;
  // Sums over the ranks of one step's counts (collective under a decomposition).
  struct Totals
  {
    std::size_t particles, ghosts, pair_contacts, wall_contacts, removed;
  };
  Totals totals_over_ranks() const;
  // The sum over the ranks of a rank's value (the value itself when serial; collective).
  double sum_over_ranks(double local) const;
  // The same element-wise, in place.
  void sum_over_ranks(std::span<double> values) const;
  // What the sensors see at the end of the step just taken; also for a measurement a scene
  // takes outside the sensors (a last snapshot).
  SensorContext sensor_context() const;
  std::size_t neighbour_rebuilds() const { return rebuilds_; }

  // Restart support (see restart.h): a full rebuild before the next step, and the pieces of
  // state that are not reachable through particles() and walls().
  void request_rebuild() { rebuild_requested_ = true; }
  VerletList& neighbour_list() { return list_; }
  void restore_clock(double time, long steps, long steps_since_sort, std::size_t removed,
                     std::int64_t next_id);
  long steps_since_sort() const { return steps_since_sort_; }
  std::int64_t next_id() const { return next_id_; }

private:
  void prepare();
  // Before the particle arrays change outside a rebuild: keep the pair history by ids.
  void begin_particle_edit();
  void advance_positions();
  void update_walls();
  void update_neighbours();
  void rebuild_neighbours();
  void compute_contact_forces();
  void apply_wall_forces();
  void apply_body_forces();
  void integrate();
  void record_sensors();
  // Wraps the owned particles along a periodic x and removes those that left the domain.
  void wrap_and_remove_lost();
  void add_periodic_images();
  double largest_radius() const;
  ContactLaw law() const { return {*model_, rolling_.get(), coefficients_}; }

  DemSettings s_;
  MaterialTable materials_;
  std::unique_ptr<ContactModel> model_;
  std::unique_ptr<RollingResistance> rolling_;
  CoefficientTable coefficients_;
  ParticleStore p_;
  WallSet walls_;
  std::vector<std::unique_ptr<WallLoads>> loads_; // by wall id, null for walls without loads
  std::vector<std::unique_ptr<Sensor>> sensors_;
  std::unique_ptr<DomainDecomposition> domain_;
  VerletList list_;
  ParticleContactWorkspace contact_work_;
  WallContactList wall_contacts_;
  AdaptivePartition wall_partition_;

  double time_ = 0.0;
  long steps_ = 0;
  long steps_since_sort_ = -1; // < 0: sort at the first rebuild
  bool prepared_ = false;
  bool rebuild_requested_ = true;
  std::size_t removed_ = 0;
  std::size_t pair_contacts_ = 0;
  double contact_power_ = 0.0;
  std::size_t wall_contact_count_ = 0;
  std::size_t wall_contacts_dropped_ = 0;
  std::size_t rebuilds_ = 0;
  std::int64_t next_id_ = 0;
};

} // namespace beltsim::dem
