#include "dem/walls/mesh_motion.h"

#include <algorithm>
#include <stdexcept>

namespace beltsim::dem {

RigidMeshMotion::RigidMeshMotion(const WallMotionSettings& s)
    : kinematics_(make_wall_kinematics(s)), start_(s.start_time), stop_(s.stop_time)
{
  if (!(stop_ >= start_))
    throw std::invalid_argument("wall motion: the stop time must not precede the start time");
}

void RigidMeshMotion::place(const MeshMotionContext& c, TriangleMesh& mesh)
{
  RigidMotion m = kinematics_->at(std::clamp(c.time, start_, stop_) - start_);
  if (!(c.time > start_ && c.time < stop_)) {
    m.velocity.setZero();
    m.angular_velocity.setZero();
  }
  x_.resize(mesh.n_vertices());
  v_.resize(mesh.n_vertices());
  for (std::size_t k = 0; k < x_.size(); ++k) {
    x_[k] = m.position(mesh.reference_vertex(k));
    v_[k] = m.velocity_at(x_[k]);
  }
  mesh.set_vertex_state(x_, v_);
}

Vec3 wall_force(const WallContactList& contacts, int wall)
{
  Vec3 f = Vec3::Zero();
  contacts.for_each([&](const WallContactRecord& r) {
    if (r.wall == wall)
      f -= r.force;
  });
  return f;
}

} // namespace beltsim::dem
