// Three-roll idler set: where its rolls touch the belt underside, and the
// contact state of each belt node on a roll (bilateral or unilateral).
#pragma once

#include "fem/trough_geometry.h"

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace beltsim::fem {

struct IdlerSet
{
  double centre_roll_length = 0.22; // m, contact length of the horizontal roll
  double wing_roll_length = 0.20;   // m, contact length of each inclined roll, from the fold
};

enum class ContactModel
{
  bilateral, // u.n = 0 on every roll line
  unilateral // active set: the belt may lift off a roll, never pass through it
};

// Contact line of one roll in the (y, z) cross-section, on the belt underside.
struct RollLine
{
  Eigen::Vector2d start, end;
  Eigen::Vector2d normal; // roll surface normal, pointing into the belt
};

// Centre roll and both wing rolls for the reference trough.  Wing rolls start
// at the underside fold point and are inclined at the trough angle.
std::vector<RollLine> idler_roll_lines(const IdlerSet& idlers, const TroughCrossSection& section);

// Homogeneous linear constraint u[dof] = sum_k coefficient_k u[dof_k].
struct LinearConstraint
{
  std::size_t dof;
  std::vector<std::pair<std::size_t, double>> entries;
};

using NodeDofs = std::array<std::size_t, 3>;

// All belt nodes on one idler line with their roll contacts.  A node is stored
// with the DoFs that carry the constraints and, for periodic spans, the DoFs of
// its periodic twin on the other end face: both rows of the residual belong to
// the same physical support, so reactions add them.
class IdlerSupports
{
public:
  IdlerSupports(std::vector<RollLine> rolls, ContactModel model);

  // Registers the node if it lies on a roll; returns whether it does.
  bool add_node(const NodeDofs& dofs, const NodeDofs& twin_dofs, const Eigen::Vector2d& yz);
  // Fixes u_x and u_y of one node: rolls turn freely and do not resist the
  // rigid sliding of the belt, which must still be removed.
  void set_pin(const NodeDofs& dofs, const NodeDofs& twin_dofs);

  std::vector<LinearConstraint> constraints() const;

  // Active-set step for the unilateral model: releases contacts that pull the
  // belt and re-activates released contacts the belt has penetrated.
  // residual = K u - f (the support force on the belt); returns true if the set changed.
  bool update_active_set(const std::vector<double>& residual, const std::vector<double>& solution);

  // Sum of the support forces on the belt, over all nodes and the pin.
  Eigen::Vector3d total_reaction(const std::vector<double>& residual) const;
  // Normal force of each roll on the belt (> 0 pushing it up), in the order of the roll lines:
  // centre, left wing, right wing [N].
  std::vector<double> roll_forces(const std::vector<double>& residual) const;

  std::size_t n_nodes() const { return nodes_.size(); }
  std::size_t n_active_contacts() const;
  ContactModel model() const { return model_; }

private:
  struct Contact
  {
    std::size_t roll;
    bool active = true;
  };
  struct Node
  {
    NodeDofs dofs, twin_dofs;
    std::vector<Contact> contacts;
  };

  Eigen::Vector3d node_force(const Node& node, const std::vector<double>& residual) const;
  // Normal force of each active contact, from R_yz = sum_k lambda_k n_k.
  std::vector<double> contact_forces(const Node& node, const std::vector<double>& residual) const;

  std::vector<RollLine> rolls_;
  ContactModel model_;
  std::vector<Node> nodes_;
  std::vector<std::pair<NodeDofs, NodeDofs>> pins_;
};

} // namespace beltsim::fem
