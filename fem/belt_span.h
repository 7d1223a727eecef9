// One idler span of the pre-tensioned, troughed belt: a thin 3D solid of
// FE_Q(2)^3, one element through the thickness, solved with a factorisation
// that is reused for every new load.  Public header: no deal.II types, so the
// DEM and coupling code can use it (the deal.II objects live in the pimpl).
#pragma once

#include "fem/belt_loads.h"
#include "fem/belt_material.h"
#include "fem/belt_surface.h"
#include "fem/idler_supports.h"
#include "fem/trough_geometry.h"

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace beltsim::fem {

struct BeltOperation
{
  double tension = 10.0e3; // N, belt pre-tension T
  double speed = 2.0;      // m/s, belt speed v
};

// Elements per span and per panel; the defaults give 47 385 DoFs.
struct FeMesh
{
  unsigned int n_along = 40;
  unsigned int n_centre = 12;
  unsigned int n_wing = 10;
};

enum class SupportModel
{
  periodic_idlers, // idler rolls at x = 0 (= x = a), periodic from span to span
  clamped_ends     // both end faces fixed: the beam-bending verification
};

// Load that does not come from the DEM.
struct SpanLoad
{
  double line_load = 0;     // N/m, material load, a uniform vertical traction on the top face
  double wing_pressure = 0; // Pa, uniform normal pressure on the wings' top faces
  bool self_weight = true;
};

struct BeltSpanParameters
{
  // The span runs over one idler pitch a = trough.length, periodic from idler to idler.
  TroughSection trough{.length = 1.2};
  BeltMaterial material;
  IdlerSet idlers;
  BeltOperation operation;
  FeMesh mesh;
  SurfaceResolution surface;
  SupportModel supports = SupportModel::periodic_idlers;
  ContactModel contact = ContactModel::unilateral;
  SpanLoad load;
};

// Profiles along x on the mid-surface.
struct BeltProfiles
{
  std::vector<double> x;             // m
  std::vector<double> centre_sag;    // m, -u_z on the centre line
  std::vector<double> wing_rotation; // rad, opening of the trough (mean of both wings), > 0 outward
};

struct SolverTimings
{
  double assemble_s = 0;
  double factorize_s = 0;       // last factorisation
  double factorize_cpu_s = 0;   // its CPU time, all threads; load inflates the wall time
  double solve_s = 0;           // last solve (forward/back substitution + constraints)
  double map_loads_s = 0;       // last BeltLoads -> right-hand side
  double extract_surface_s = 0; // last solution -> BeltSurface
  unsigned int factorizations = 0;
};

class BeltSpan
{
public:
  // Builds the mesh, assembles and factorises, and solves under the SpanLoad.
  explicit BeltSpan(const BeltSpanParameters& parameters);
  ~BeltSpan();
  BeltSpan(const BeltSpan&) = delete;
  BeltSpan& operator=(const BeltSpan&) = delete;

  // Solves under the SpanLoad plus DEM forces on the surface vertices, and
  // updates surface().  Reuses the factorisation unless the unilateral
  // supports change their contact set.
  void solve(const BeltLoads& loads);

  // The deformed top surface of the last solve.
  const BeltSurface& surface() const;
  // The same vertices and triangles in the reference (idler) shape: where
  // loads given on the undeformed belt, such as a PressureField, act.
  BeltSurface reference_surface() const;

  // T - m' v^2: tension seen by an axially moving belt (m' = mass per length).
  double effective_tension() const;
  std::size_t n_dofs() const;
  const SolverTimings& timings() const;
  const BeltSpanParameters& parameters() const;

  BeltProfiles profiles(unsigned int n_points) const;
  // Displacement at the mid-surface point (x, s) (s: arc length from the centre line).
  Eigen::Vector3d midsurface_displacement(double x, double s) const;
  // Rotation (rad) of the mid-surface chord from s0 out to s1 at x, > 0 when it
  // turns flatter, as a wing does when the trough opens: fold -> edge is the
  // opening of profiles(); a short chord is the local slope change there.
  double chord_rotation(double x, double s0, double s1) const;
  // Displacement at a physical point, by deal.II point location (slow; for checks).
  Eigen::Vector3d displacement_at(const Eigen::Vector3d& point) const;

  // Force of the supports on the belt, and the total applied load (SpanLoad + BeltLoads).
  Eigen::Vector3d total_support_reaction() const;
  // Normal force of each idler roll on the belt: centre, left wing, right wing [N] (periodic
  // idlers only).
  std::vector<double> roll_forces() const;
  Eigen::Vector3d total_applied_load() const;
  std::size_t n_active_contacts() const;

  // <directory>/<basename>.vtu and .pvd: displacement and cell stresses.
  void write_vtu(const std::string& directory, const std::string& basename) const;

  struct Impl;

private:
  std::unique_ptr<Impl> impl_;
};

} // namespace beltsim::fem
