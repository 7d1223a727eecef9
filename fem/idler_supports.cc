#include "fem/idler_supports.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace beltsim::fem {

std::vector<RollLine> idler_roll_lines(const IdlerSet& idlers, const TroughCrossSection& section)
{
  const double h = section.thickness() / 2;
  const double z_bottom = section.point(0, -h).y();
  std::vector<RollLine> rolls;
  rolls.push_back({{-idlers.centre_roll_length / 2, z_bottom},
                   {idlers.centre_roll_length / 2, z_bottom},
                   section.normal(Panel::centre)});
  for (const Panel wing : {Panel::left_wing, Panel::right_wing}) {
    const double side = trough::side_sign(wing);
    const Eigen::Vector2d fold = section.point(side * section.fold_s(), -h);
    // Outward along the wing is +tangent on the right, -tangent on the left.
    const Eigen::Vector2d outward = side * section.tangent(wing);
    rolls.push_back({fold, fold + idlers.wing_roll_length * outward, section.normal(wing)});
  }
  return rolls;
}

IdlerSupports::IdlerSupports(std::vector<RollLine> rolls, ContactModel model)
    : rolls_(std::move(rolls)), model_(model)
{
}

bool IdlerSupports::add_node(const NodeDofs& dofs, const NodeDofs& twin_dofs,
                             const Eigen::Vector2d& yz)
{
  Node node{dofs, twin_dofs, {}};
  for (std::size_t r = 0; r < rolls_.size(); ++r) {
    const RollLine& roll = rolls_[r];
    const Eigen::Vector2d d = roll.end - roll.start;
    const double along = std::clamp((yz - roll.start).dot(d) / d.squaredNorm(), 0.0, 1.0);
    const double distance = (roll.start + along * d - yz).norm();
    if (distance > 1e-9 * d.norm())
      continue;
    // A node on two rolls with parallel normals (flat belt) needs one contact.
    const bool duplicate = std::any_of(node.contacts.begin(), node.contacts.end(), [&](auto& c) {
      return std::abs(rolls_[c.roll].normal.dot(roll.normal)) > 1 - 1e-12;
    });
    if (!duplicate)
      node.contacts.push_back({r});
  }
  if (node.contacts.empty())
    return false;
  nodes_.push_back(std::move(node));
  return true;
}

void IdlerSupports::set_pin(const NodeDofs& dofs, const NodeDofs& twin_dofs)
{
  pins_.emplace_back(dofs, twin_dofs);
}

std::vector<LinearConstraint> IdlerSupports::constraints() const
{
  std::vector<LinearConstraint> out;
  for (const Node& node : nodes_) {
    std::vector<Eigen::Vector2d> normals;
    for (const Contact& c : node.contacts)
      if (c.active)
        normals.push_back(rolls_[c.roll].normal);
    if (normals.size() >= 2) {
      // Two non-parallel roll normals in the (y, z) plane fix u_y and u_z.
      out.push_back({node.dofs[1], {}});
      out.push_back({node.dofs[2], {}});
    } else if (normals.size() == 1) {
      // u.n = 0 solved for the dominant component: u_k = -(n_j / n_k) u_j.
      const Eigen::Vector2d& n = normals.front();
      const bool z_dominant = std::abs(n.y()) >= std::abs(n.x());
      const std::size_t k = z_dominant ? 2 : 1, j = z_dominant ? 1 : 2;
      const double nk = z_dominant ? n.y() : n.x(), nj = z_dominant ? n.x() : n.y();
      LinearConstraint line{node.dofs[k], {}};
      if (nj != 0)
        line.entries.push_back({node.dofs[j], -nj / nk});
      out.push_back(std::move(line));
    }
  }
  for (const auto& pin : pins_) {
    out.push_back({pin.first[0], {}});
    out.push_back({pin.first[1], {}});
  }
  return out;
}

namespace {
// Force on one physical node; a node without periodic twin passes its own DoFs twice.
Eigen::Vector3d dof_force(const NodeDofs& dofs, const NodeDofs& twin,
                          const std::vector<double>& residual)
{
  Eigen::Vector3d f;
  for (int c = 0; c < 3; ++c)
    f[c] = residual[dofs[c]] + (twin[c] != dofs[c] ? residual[twin[c]] : 0.0);
  return f;
}
} // namespace

Eigen::Vector3d IdlerSupports::node_force(const Node& node,
                                          const std::vector<double>& residual) const
{
  return dof_force(node.dofs, node.twin_dofs, residual);
}

std::vector<double> IdlerSupports::contact_forces(const Node& node,
                                                  const std::vector<double>& residual) const
{
  const Eigen::Vector3d f = node_force(node, residual);
  const Eigen::Vector2d f_yz(f.y(), f.z());
  std::vector<std::size_t> active;
  for (std::size_t k = 0; k < node.contacts.size(); ++k)
    if (node.contacts[k].active)
      active.push_back(k);
  std::vector<double> lambda(node.contacts.size(), 0.0);
  if (active.size() == 1) {
    lambda[active[0]] = f_yz.dot(rolls_[node.contacts[active[0]].roll].normal);
  } else if (active.size() == 2) {
    Eigen::Matrix2d n;
    n.col(0) = rolls_[node.contacts[active[0]].roll].normal;
    n.col(1) = rolls_[node.contacts[active[1]].roll].normal;
    const Eigen::Vector2d l = n.partialPivLu().solve(f_yz);
    lambda[active[0]] = l[0];
    lambda[active[1]] = l[1];
  } else if (active.size() > 2) {
    throw std::logic_error("IdlerSupports: more than two rolls at one node");
  }
  return lambda;
}

bool IdlerSupports::update_active_set(const std::vector<double>& residual,
                                      const std::vector<double>& solution)
{
  if (model_ == ContactModel::bilateral)
    return false;
  // Scales for the tolerances: the largest contact force and displacement.
  double force_scale = 0, displacement_scale = 0;
  for (const Node& node : nodes_)
    force_scale = std::max(force_scale, node_force(node, residual).norm());
  for (double u : solution)
    displacement_scale = std::max(displacement_scale, std::abs(u));

  bool changed = false;
  for (Node& node : nodes_) {
    const std::vector<double> lambda = contact_forces(node, residual);
    const Eigen::Vector2d u_yz(solution[node.dofs[1]], solution[node.dofs[2]]);
    for (std::size_t k = 0; k < node.contacts.size(); ++k) {
      Contact& c = node.contacts[k];
      // Tension in the contact: the roll would have to pull the belt down.
      if (c.active && lambda[k] < -1e-9 * force_scale) {
        c.active = false;
        changed = true;
      }
      // Gap u.n < 0: the belt has moved into the roll.
      else if (!c.active && u_yz.dot(rolls_[c.roll].normal) < -1e-9 * displacement_scale) {
        c.active = true;
        changed = true;
      }
    }
  }
  return changed;
}

Eigen::Vector3d IdlerSupports::total_reaction(const std::vector<double>& residual) const
{
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Node& node : nodes_)
    sum += node_force(node, residual);
  // A pin on a roll node is already counted.
  for (const auto& [dofs, twin] : pins_)
    if (std::none_of(nodes_.begin(), nodes_.end(), [&](auto& n) { return n.dofs == dofs; }))
      sum += dof_force(dofs, twin, residual);
  return sum;
}

std::vector<double> IdlerSupports::roll_forces(const std::vector<double>& residual) const
{
  std::vector<double> sum(rolls_.size(), 0.0);
  for (const Node& node : nodes_) {
    const std::vector<double> lambda = contact_forces(node, residual);
    for (std::size_t k = 0; k < node.contacts.size(); ++k)
      sum[node.contacts[k].roll] += lambda[k];
  }
  return sum;
}

std::size_t IdlerSupports::n_active_contacts() const
{
  std::size_t n = 0;
  for (const Node& node : nodes_)
    for (const Contact& c : node.contacts)
      n += c.active;
  return n;
}

} // namespace beltsim::fem
