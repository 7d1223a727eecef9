#include "fem/sparse_cholesky.h"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>
#include <algorithm>
#include <stdexcept>
#include <utility>

namespace beltsim::fem {

struct SparseCholesky::Factor
{
  // CHOLMOD reads the upper triangle of a compressed-column matrix, which is
  // the lower triangle of our compressed rows with no transpose (A symmetric).
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Upper> llt;
  std::size_t n = 0;
};

SparseCholesky::SparseCholesky() : factor_(std::make_unique<Factor>()) {}

SparseCholesky::~SparseCholesky() = default;

void SparseCholesky::factorize(std::size_t n, const std::vector<std::size_t>& row_start,
                               const std::vector<unsigned int>& columns,
                               const std::vector<double>& values)
{
  // Column `row` of the upper triangle, rows sorted: a direct copy, no triplets.
  std::vector<int> outer{0}, inner;
  std::vector<double> entries;
  inner.reserve(values.size() / 2 + n);
  entries.reserve(values.size() / 2 + n);
  std::vector<std::pair<unsigned int, double>> column;
  for (std::size_t row = 0; row < n; ++row) {
    column.clear();
    for (std::size_t k = row_start[row]; k < row_start[row + 1]; ++k)
      if (columns[k] <= row && values[k] != 0.0)
        column.emplace_back(columns[k], values[k]);
    std::sort(column.begin(), column.end());
    for (const auto& [index, value] : column) {
      inner.push_back(static_cast<int>(index));
      entries.push_back(value);
    }
    outer.push_back(static_cast<int>(inner.size()));
  }
  Eigen::SparseMatrix<double> a(n, n);
  a.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(outer.begin(), outer.end(), a.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), a.innerIndexPtr());
  std::copy(entries.begin(), entries.end(), a.valuePtr());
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
