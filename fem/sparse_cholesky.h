// Sparse direct solver for the symmetric positive definite span matrix:
// supernodal Cholesky from CHOLMOD, factorised once and reused for every load.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

namespace beltsim::fem {

class SparseCholesky
{
public:
  SparseCholesky();
  ~SparseCholesky();

  // Factorises the matrix given in compressed rows (any order within a row);
  // only the lower triangle is read.
  void factorize(std::size_t n, const std::vector<std::size_t>& row_start,
                 const std::vector<unsigned int>& columns, const std::vector<double>& values);
  // x = A^{-1} b, in place.
  void solve(double* b) const;

private:
  struct Factor;
  std::unique_ptr<Factor> factor_;
};

} // namespace beltsim::fem
