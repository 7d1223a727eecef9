#include "dem/walls/wall_kinematics.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace beltsim::dem {

namespace {

class Fixed final : public WallKinematics
{
public:
  RigidMotion at(double) const override { return {}; }
};

class Translation final : public WallKinematics
{
public:
  explicit Translation(const Vec3& v) : v_(v) {}
  RigidMotion at(double t) const override
  {
    RigidMotion m;
    m.translation = v_ * t;
    m.velocity = v_;
    return m;
  }

private:
  Vec3 v_;
};

// Rotation about a fixed axis by angle(t) with rate angle'(t).
class AxisRotation final : public WallKinematics
{
public:
  AxisRotation(const WallMotionSettings& s) : s_(s), axis_(s.axis.normalized())
  {
    if (s.axis.norm() == 0.0)
      throw std::invalid_argument("wall rotation: zero axis");
  }
  RigidMotion at(double t) const override
  {
    double angle, rate;
    if (s_.kind == WallMotionKind::rotation) {
      angle = s_.rate * t;
      rate = s_.rate;
    } else {
      const double w = 2.0 * std::numbers::pi * s_.frequency;
      angle = s_.amplitude * std::sin(w * t + s_.phase);
      rate = s_.amplitude * w * std::cos(w * t + s_.phase);
    }
    RigidMotion m;
    m.rotation = Eigen::AngleAxisd(angle, axis_).toRotationMatrix();
    m.centre = s_.centre;
    m.angular_velocity = rate * axis_;
    return m;
  }

private:
  WallMotionSettings s_;
  Vec3 axis_;
};

} // namespace

std::unique_ptr<WallKinematics> make_wall_kinematics(const WallMotionSettings& s)
{
  switch (s.kind) {
  case WallMotionKind::fixed:
    return std::make_unique<Fixed>();
  case WallMotionKind::translation:
    return std::make_unique<Translation>(s.velocity);
  case WallMotionKind::rotation:
  case WallMotionKind::oscillation:
    return std::make_unique<AxisRotation>(s);
  default:
    throw std::invalid_argument("unknown wall motion");
  }
}

} // namespace beltsim::dem
