#include "diagnosis/score_test.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace beltsim::diagnosis {

ProjectedFrame::ProjectedFrame(std::vector<double> sigma, std::vector<SharedError> shared,
                               const Eigen::MatrixXd& nuisance)
    : sigma_(std::move(sigma))
{
  const Eigen::Index n = static_cast<Eigen::Index>(sigma_.size());
  if (nuisance.cols() > 0 && nuisance.rows() != n)
    throw std::invalid_argument("ProjectedFrame: nuisance rows differ from the cells");
  for (const SharedError& g : shared) {
    if (!g.loading.empty() && g.loading.size() != g.cells.size())
      throw std::invalid_argument("ProjectedFrame: a loading per cell of the group is needed");
    Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
    for (std::size_t k = 0; k < g.cells.size(); ++k)
      b(static_cast<Eigen::Index>(g.cells[k])) =
          (g.loading.empty() ? 1.0 : g.loading[k]) / sigma_[g.cells[k]];
    b = shared_part(std::move(b));
    const double b2 = b.squaredNorm();
    if (g.variance <= 0.0 || b2 <= 0.0)
      continue;
    reflectors_.push_back({b / std::sqrt(b2), 1.0 - 1.0 / std::sqrt(1.0 + g.variance * b2)});
  }
  Eigen::MatrixXd x = nuisance;
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    Eigen::VectorXd v = x.col(c);
    for (Eigen::Index i = 0; i < n; ++i)
      v(i) /= sigma_[i];
    x.col(c) = shared_part(std::move(v));
  }
  // Modified Gram-Schmidt, by hand: Eigen's HouseholderQR miscompiles with GCC 12 and AVX-512
  // (-march=native), giving a basis of the wrong space.
  q_ = Eigen::MatrixXd(n, 0);
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    Eigen::VectorXd v = x.col(c);
    for (Eigen::Index j = 0; j < q_.cols(); ++j)
      v -= q_.col(j).dot(v) * q_.col(j);
    if (v.norm() <= 1e-12 * x.col(c).norm())
      continue; // dependent on the columns before it
    q_.conservativeResize(n, q_.cols() + 1);
    q_.col(q_.cols() - 1) = v.normalized();
  }
}

Eigen::VectorXd ProjectedFrame::whiten(const std::vector<double>& cells) const
{
  Eigen::VectorXd w(static_cast<Eigen::Index>(cells.size()));
  for (std::size_t k = 0; k < cells.size(); ++k)
    w(k) = cells[k] / sigma_[k];
  return shared_part(std::move(w));
}

Eigen::VectorXd ProjectedFrame::weights(const Eigen::VectorXd& v) const
{
  // W = B D^-1/2, so W' v = D^-1/2 B' v.
  Eigen::VectorXd w = shared_part_transposed(v);
  for (Eigen::Index k = 0; k < w.size(); ++k)
    w(k) /= sigma_[k];
  return w;
}

Eigen::VectorXd ProjectedFrame::shared_part(Eigen::VectorXd w) const
{
  for (const Reflector& r : reflectors_)
    w -= r.c * r.u.dot(w) * r.u;
  return w;
}

Eigen::VectorXd ProjectedFrame::shared_part_transposed(Eigen::VectorXd w) const
{
  for (auto r = reflectors_.rbegin(); r != reflectors_.rend(); ++r)
    w -= r->c * r->u.dot(w) * r->u;
  return w;
}

Eigen::VectorXd ProjectedFrame::project(const Eigen::VectorXd& w) const
{
  return w - q_ * (q_.transpose() * w);
}

Score score_test(const Eigen::VectorXd& residual, const Eigen::VectorXd& signature)
{
  Score s;
  s.information = signature.squaredNorm();
  if (s.information <= 0.0)
    return s;
  const double zr = signature.dot(residual);
  s.lm = zr * zr / s.information;
  s.step = zr / s.information;
  return s;
}

double signature_cosine(const Eigen::VectorXd& a, const Eigen::VectorXd& b)
{
  const double n = a.norm() * b.norm();
  return n > 0.0 ? a.dot(b) / n : 0.0;
}

} // namespace beltsim::diagnosis
