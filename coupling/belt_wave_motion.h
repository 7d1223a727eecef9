#pragma once
// The running belt as a mesh motion.  In the lab (idler) frame the belt's shape is steady and its
// surface runs at the belt speed v; in the belt frame the material is nearly at rest and the sag
// travels through the belt as a wave: a vertex at material coordinate X takes the lab-frame
// displacement at X + phase(t), phase = the integral of v dt.  Which frame a span runs in is a
// choice of cost (docs/coupling.md); both give the same physics by Galilean invariance.

#include "coupling/belt_wall.h"
#include "coupling/periodic_belt_field.h"
#include "dem/walls/mesh_motion.h"

namespace beltsim::coupling {

enum class Frame
{
  belt, // mesh vertices ride with the belt, the shape passes as a wave
  lab   // the mesh holds the steady shape, its surface runs at v
};

class BeltWaveMotion final : public dem::MeshMotion
{
public:
  BeltWaveMotion(const BeltWall& wall, Frame frame, PeriodicBeltField shape);

  // The belt speed changes linearly from its value at t0 to `speed` over [t0, t0 + ramp] [m/s].
  void ramp_speed(double t0, double ramp, double speed);
  // The shape changes smoothly (zero rate at both ends) from its value at t0 into `target` over
  // [t0, t0 + ramp].
  void blend_to(double t0, double ramp, PeriodicBeltField target);

  Frame frame() const { return frame_; }
  double speed(double t) const;
  // Distance the belt has run since the start [m].
  double phase(double t) const;
  // Where along the periodic DEM box of all spans, in the lab frame, a belt point of material
  // coordinate X is at t: in [0, spans a).
  double box_x(double material_x, double t) const;
  // The same within its idler span: in [0, a).
  double lab_x(double material_x, double t) const;
  // The shape the belt takes at t.
  PeriodicBeltField shape(double t) const;

  void place(const dem::MeshMotionContext& c, dem::TriangleMesh& mesh) override;
  void write_state(dem::OutputArchive& out) const override;
  void read_state(dem::InputArchive& in) override;

private:
  double blend_fraction(double t) const;
  double blend_rate(double t) const;

  const BeltWall& wall_;
  Frame frame_;
  PeriodicBeltField from_, to_;
  double blend_start_ = 0.0, blend_ramp_ = 0.0;
  // Speed ramp: v0 before t0, v1 after t1, linear between; phase0 is the phase at t0.
  double t0_ = 0.0, t1_ = 0.0, v0_ = 0.0, v1_ = 0.0, phase0_ = 0.0;
  std::vector<Vec3> x_, v_;
  bool placed_at_rest_ = false; // the mesh holds a shape that neither travels nor blends
};

} // namespace beltsim::coupling
