#pragma once
// How a mesh wall moves: one object per moving mesh, registered on the wall
// (WallSet::set_motion) and asked by the DEM, inside every step, to place the mesh's vertices
// and vertex velocities at the step's new time level.  Rigid kinematics, the rig's pivoting
// sides, the calibration's lifted tube, the shear cell's servo plate and the coupled belt are
// all motions; no scene moves a mesh by hand between steps.

#include "dem/core/binary_archive.h"
#include "dem/walls/triangle_mesh.h"
#include "dem/walls/wall_contact_list.h"
#include "dem/walls/wall_kinematics.h"

#include <memory>
#include <vector>

namespace beltsim::dem {

struct MeshMotionContext
{
  double time; // the time level to place the mesh at [s]
  double dt;   // time step [s]
  int wall;    // the mesh's wall id
  // The particle-wall contacts of the step before (none before the first step), for motions
  // that respond to the load on their wall.
  const WallContactList& last_contacts;
};

class MeshMotion
{
public:
  virtual ~MeshMotion() = default;
  // Sets the mesh's vertices and vertex velocities (TriangleMesh::set_vertex_state) for c.time.
  // Called once per step, and once more for the initial forces before the first step.
  virtual void place(const MeshMotionContext& c, TriangleMesh& mesh) = 0;
  // Restart state of a motion that integrates something in time (a servo); none by default.
  virtual void write_state(OutputArchive&) const {}
  virtual void read_state(InputArchive&) {}
};

// A rigid motion (wall_kinematics.h) of the whole mesh from its reference placement, running
// from settings.start_time to settings.stop_time: before, the mesh rests in its reference
// placement, after, in the placement the motion reached.
class RigidMeshMotion final : public MeshMotion
{
public:
  explicit RigidMeshMotion(const WallMotionSettings& s);
  void place(const MeshMotionContext& c, TriangleMesh& mesh) override;

private:
  std::unique_ptr<WallKinematics> kinematics_;
  double start_, stop_;
  std::vector<Vec3> x_, v_; // reused every step
};

// Force of the particles on wall `wall` in the contacts `contacts` [N].
Vec3 wall_force(const WallContactList& contacts, int wall);

} // namespace beltsim::dem
