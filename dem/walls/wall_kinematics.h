#pragma once

#include "dem/core/vec3.h"

#include <limits>
#include <memory>

namespace beltsim::dem {

enum class WallMotionKind
{
  fixed,
  translation, // x = X + v t
  rotation,    // angle = rate * t about an axis through a centre
  oscillation  // angle = A sin(2 pi f t + phi) about an axis through a centre
};

struct WallMotionSettings
{
  WallMotionKind kind = WallMotionKind::fixed;
  Vec3 velocity = Vec3::Zero(); // translation [m/s]
  Vec3 centre = Vec3::Zero();   // a point on the rotation axis [m]
  Vec3 axis = Vec3::UnitZ();    // rotation axis (normalised on use)
  double rate = 0.0;            // rotation [rad/s]
  double amplitude = 0.0;       // oscillation A [rad]
  double frequency = 0.0;       // oscillation f [Hz]
  double phase = 0.0;           // oscillation phi [rad]
  // The motion runs from start_time to stop_time, its own clock t counting from start_time
  // (RigidMeshMotion) [s].
  double start_time = 0.0;
  double stop_time = std::numeric_limits<double>::infinity();
};

// Rigid placement at a time: x = centre + R (X - centre) + translation and
// v(x) = velocity + angular_velocity x (x - centre - translation), X the reference position.
struct RigidMotion
{
  Mat3 rotation = Mat3::Identity();
  Vec3 centre = Vec3::Zero();
  Vec3 translation = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();

  Vec3 position(const Vec3& reference) const
  {
    return centre + rotation * (reference - centre) + translation;
  }
  Vec3 velocity_at(const Vec3& x) const
  {
    return velocity + angular_velocity.cross(x - centre - translation);
  }
};

// Prescribed wall motion as a function of time.
class WallKinematics
{
public:
  virtual ~WallKinematics() = default;
  virtual RigidMotion at(double t) const = 0;
};

std::unique_ptr<WallKinematics> make_wall_kinematics(const WallMotionSettings& s);

} // namespace beltsim::dem
