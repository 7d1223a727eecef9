#include "rig/side_motion.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace beltsim::rig {

DriveSideAngle::DriveSideAngle(const DriveSettings& s) : s_(s)
{
  if (!(s.frequency > 0.0) || !(s.stroke >= 0.0) || !(s.lever_arm > 0.5 * s.stroke))
    throw std::invalid_argument(
        "rig motion: frequency must be positive and lever arm above half the stroke");
}

double DriveSideAngle::angle(double tau) const
{
  const double s = 0.5 * s_.stroke * std::sin(2.0 * std::numbers::pi * s_.frequency * tau);
  return s_.mean_angle + std::asin(s / s_.lever_arm);
}

double DriveSideAngle::rate(double tau) const
{
  // dβ/dt = s'(t) / sqrt(r_a² - s²), s'(t) = ½·stroke·2πf·cos 2πft.
  const double w = 2.0 * std::numbers::pi * s_.frequency;
  const double s = 0.5 * s_.stroke * std::sin(w * tau);
  const double ds = 0.5 * s_.stroke * w * std::cos(w * tau);
  return ds / std::sqrt(s_.lever_arm * s_.lever_arm - s * s);
}

TableSideAngle::TableSideAngle(std::vector<double> time, std::vector<double> angle)
    : t_(std::move(time)), beta_(std::move(angle))
{
  if (t_.size() < 2 || t_.size() != beta_.size())
    throw std::invalid_argument("rig/angle table: needs at least two (time, angle) rows");
  for (std::size_t i = 1; i < t_.size(); ++i)
    if (!(t_[i] > t_[i - 1]))
      throw std::invalid_argument("rig/angle table: times must increase");
  period_ = t_.back() - t_.front();
  if (std::abs(beta_.back() - beta_.front()) > 1e-6)
    throw std::invalid_argument(
        "rig/angle table: the first and last angle must agree (the table is one repeated cycle)");
}

std::size_t TableSideAngle::segment(double tau, double& local) const
{
  local = t_.front() + (tau - t_.front()) - period_ * std::floor((tau - t_.front()) / period_);
  std::size_t i = 0;
  while (i + 2 < t_.size() && local >= t_[i + 1])
    ++i;
  return i;
}

double TableSideAngle::angle(double tau) const
{
  double local;
  const std::size_t i = segment(tau, local);
  const double w = (local - t_[i]) / (t_[i + 1] - t_[i]);
  return beta_[i] + w * (beta_[i + 1] - beta_[i]);
}

double TableSideAngle::rate(double tau) const
{
  double local;
  const std::size_t i = segment(tau, local);
  return (beta_[i + 1] - beta_[i]) / (t_[i + 1] - t_[i]);
}

std::unique_ptr<SideAngle> read_side_angle_table(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw std::invalid_argument("rig/angle table: cannot open '" + path + "'");
  std::vector<double> t, beta;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos)
      continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream row(line);
    double time, degrees;
    if (!(row >> time >> degrees)) {
      if (n == 1)
        continue; // header
      throw std::invalid_argument("rig/angle table: " + path + ":" + std::to_string(n) +
                                  ": expected 'time, angle'");
    }
    t.push_back(time);
    beta.push_back(degrees * std::numbers::pi / 180.0);
  }
  return std::make_unique<TableSideAngle>(std::move(t), std::move(beta));
}

SideKinematics::SideKinematics(const RigGeometry& g, Panel s, const SideAngle& angle,
                               double t_start)
    : hinge_(g.junction(s)), axis_(side_sign(s), 0.0, 0.0), mean_angle_(g.trough.wing_angle),
      angle_(angle), t_start_(t_start)
{
}

dem::RigidMotion SideKinematics::at(double t) const
{
  const double tau = std::max(0.0, t - t_start_);
  const double turn = t < t_start_ ? 0.0 : angle_.angle(tau) - mean_angle_;
  const double rate = t < t_start_ ? 0.0 : angle_.rate(tau);
  dem::RigidMotion m;
  m.rotation = Eigen::AngleAxisd(turn, axis_).toRotationMatrix();
  m.centre = hinge_;
  m.angular_velocity = rate * axis_;
  return m;
}

TroughSideMotion::TroughSideMotion(const RigGeometry& g, const SideAngle& angle, double t_start)
    : g_(g), left_(g, Panel::left_wing, angle, t_start),
      right_(g, Panel::right_wing, angle, t_start)
{
}

void TroughSideMotion::place(const dem::MeshMotionContext& c, dem::TriangleMesh& mesh)
{
  const dem::RigidMotion motion[2] = {left_.at(c.time), right_.at(c.time)};
  x_.resize(mesh.n_vertices());
  v_.resize(mesh.n_vertices());
  for (std::size_t i = 0; i < x_.size(); ++i) {
    x_[i] = mesh.reference_vertex(i);
    v_[i] = dem::Vec3::Zero();
    if (const auto side = moving_side(g_, x_[i])) {
      const dem::RigidMotion& m = motion[wing_index(*side)];
      x_[i] = m.position(x_[i]);
      v_[i] = m.velocity_at(x_[i]);
    }
  }
  mesh.set_vertex_state(x_, v_);
}

} // namespace beltsim::rig
