// Precomputed evaluation of the FE displacement at fixed material points, and
// its transpose, which spreads point forces onto the DoFs.  Plain data: the
// deal.II side fills it once, the coupling then needs no point location.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace beltsim::fem {

class FieldSampler
{
public:
  // One scalar DoF's contribution to a point: shape value and its x-derivative.
  struct Term
  {
    std::size_t dof;
    int component;
    double value;
    double x_derivative;
  };

  void add_point(const Eigen::Vector3d& reference_position, const std::vector<Term>& terms);

  std::size_t size() const { return reference_.size(); }
  const Eigen::Vector3d& reference_position(std::size_t i) const { return reference_[i]; }

  // u(X_i) = sum_k N_k(X_i) u_k.
  Eigen::Vector3d displacement(std::size_t i, const double* u) const;
  // du/dx(X_i), for the belt's running direction on the deformed surface.
  Eigen::Vector3d displacement_x_derivative(std::size_t i, const double* u) const;
  // rhs_k += sum_i N_k(X_i) . F_i: a point force does virtual work F_i . v(X_i).
  void add_point_forces(const std::vector<Eigen::Vector3d>& forces, double* rhs) const;

private:
  std::vector<Eigen::Vector3d> reference_;
  std::vector<std::size_t> first_term_; // CSR row starts, size() + 1 entries
  std::vector<Term> terms_;
};

} // namespace beltsim::fem
