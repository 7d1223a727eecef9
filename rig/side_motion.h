#pragma once
// How the rig's sides pivot.  The paper's drive (Section 3, Fig. 4) is a plate oscillating
// vertically, s(t) = ½·stroke·sin 2πft, pulling the sides through turnbuckles at the lever arm
// r_a from the hinge, so the side angle is β(t) = β₀ + asin(s(t)/r_a).  Phase 0.25 (s at its
// top) is the steepest, "closed" state; phase 0.75 the flattest, "open" one - the convention of
// the LIGGGHTS reference (shared/bench/liggghts/analyse.py).  Measured motion can instead come
// from a table of angle against time.

#include "dem/walls/mesh_motion.h"
#include "rig/rig_geometry.h"

#include <memory>
#include <vector>

namespace beltsim::rig {

// Side angle β [rad] against the time τ since the oscillation started.
class SideAngle
{
public:
  virtual ~SideAngle() = default;
  virtual double angle(double tau) const = 0;
  virtual double rate(double tau) const = 0; // dβ/dτ [rad/s]
  virtual double frequency() const = 0;      // of the cycle the phase windows refer to [Hz]
};

struct DriveSettings
{
  double mean_angle = 0.0; // β₀ [rad]
  double frequency = 2.5;  // f [Hz]
  double stroke = 0.012;   // peak to peak [m]
  double lever_arm = 0.19; // r_a [m]
};

class DriveSideAngle final : public SideAngle
{
public:
  explicit DriveSideAngle(const DriveSettings& s);
  double angle(double tau) const override;
  double rate(double tau) const override;
  double frequency() const override { return s_.frequency; }

private:
  DriveSettings s_;
};

// Piecewise-linear β(τ) through (time, angle) rows, repeated with the table's duration as period
// (a measured cycle); the first and the last angle must agree.
class TableSideAngle final : public SideAngle
{
public:
  TableSideAngle(std::vector<double> time, std::vector<double> angle);
  double angle(double tau) const override;
  double rate(double tau) const override;
  double frequency() const override { return 1.0 / period_; }

private:
  std::size_t segment(double tau, double& local) const;

  std::vector<double> t_, beta_;
  double period_;
};

// Reads a CSV of "time [s], side angle [deg]" rows (a header line is allowed).
std::unique_ptr<SideAngle> read_side_angle_table(const std::string& path);

// The rigid motion of one side: rotation about its junction axis by β(t - t_start) - β₀, so the
// angle grows on both sides (the left side turns about -x, the right about +x).
class SideKinematics final : public dem::WallKinematics
{
public:
  SideKinematics(const RigGeometry& g, Panel s, const SideAngle& angle, double t_start);
  dem::RigidMotion at(double t) const override;

private:
  dem::Vec3 hinge_;
  dem::Vec3 axis_;
  double mean_angle_;
  const SideAngle& angle_;
  double t_start_;
};

// The motion of the trough mesh (trough_mesh()): each side's vertices turn with that side's
// kinematics, the hinge vertices and the base stay.
class TroughSideMotion final : public dem::MeshMotion
{
public:
  TroughSideMotion(const RigGeometry& g, const SideAngle& angle, double t_start);
  void place(const dem::MeshMotionContext& c, dem::TriangleMesh& mesh) override;

private:
  RigGeometry g_;
  SideKinematics left_, right_;
  std::vector<dem::Vec3> x_, v_; // reused every step
};

} // namespace beltsim::rig
