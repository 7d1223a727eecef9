#include "fem/field_sampler.h"

#include <stdexcept>

namespace beltsim::fem {

void FieldSampler::add_point(const Eigen::Vector3d& reference_position,
                             const std::vector<Term>& terms)
{
  if (first_term_.empty())
    first_term_.push_back(0);
  reference_.push_back(reference_position);
  terms_.insert(terms_.end(), terms.begin(), terms.end());
  first_term_.push_back(terms_.size());
}

Eigen::Vector3d FieldSampler::displacement(std::size_t i, const double* u) const
{
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  for (std::size_t k = first_term_[i]; k < first_term_[i + 1]; ++k)
    d[terms_[k].component] += terms_[k].value * u[terms_[k].dof];
  return d;
}

Eigen::Vector3d FieldSampler::displacement_x_derivative(std::size_t i, const double* u) const
{
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  for (std::size_t k = first_term_[i]; k < first_term_[i + 1]; ++k)
    d[terms_[k].component] += terms_[k].x_derivative * u[terms_[k].dof];
  return d;
}

void FieldSampler::add_point_forces(const std::vector<Eigen::Vector3d>& forces, double* rhs) const
{
  if (forces.size() != size())
    throw std::invalid_argument("FieldSampler: one force per sample point");
  for (std::size_t i = 0; i < size(); ++i)
    for (std::size_t k = first_term_[i]; k < first_term_[i + 1]; ++k)
      rhs[terms_[k].dof] += terms_[k].value * forces[i][terms_[k].component];
}

} // namespace beltsim::fem
