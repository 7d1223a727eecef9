#include "fem/sparse_cholesky.h"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>
#include <stdexcept>

namespace beltsim::fem {

struct SparseCholesky::Factor
{
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> llt;
  std::size_t n = 0;
};

SparseCholesky::SparseCholesky() : factor_(std::make_unique<Factor>()) {}

SparseCholesky::~SparseCholesky() = default;

void SparseCholesky::factorize(std::size_t n, const std::vector<std::size_t>& row_start,
                               const std::vector<unsigned int>& columns,
                               const std::vector<double>& values)
{
  std::vector<Eigen::Triplet<double>> lower;
  lower.reserve(values.size() / 2 + n);
  for (std::size_t row = 0; row < n; ++row)
    for (std::size_t k = row_start[row]; k < row_start[row + 1]; ++k)
      if (columns[k] <= row && values[k] != 0.0)
        lower.emplace_back(row, columns[k], values[k]);
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(lower.begin(), lower.end());
  factor_->llt.compute(a);
  if (factor_->llt.info() != Eigen::Success)
    throw std::runtime_error("SparseCholesky: matrix is not positive definite");
  factor_->n = n;
}

void SparseCholesky::solve(double* b) const
{
  Eigen::Map<Eigen::VectorXd> x(b, factor_->n);
  const Eigen::VectorXd solution = factor_->llt.solve(x);
  x = solution;
}

} // namespace beltsim::fem
