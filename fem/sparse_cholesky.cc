#include "fem/sparse_cholesky.h"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>
#include <SuiteSparse_config.h>
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <dlfcn.h>
#include <mutex>
#include <stdexcept>
#include <sys/mman.h>
#include <utility>

namespace beltsim::fem {
namespace {

// CHOLMOD's large blocks (the factor of the default mesh is about 100 MB) on
// transparent huge pages: first touching them in 4 KB pages costs more than
// the factorisation's flops on this VM (about 140 000 page faults, 2 s of
// system time).  Debian's default THP mode, `madvise`, needs the hint.
void advise_huge_pages(void* block, std::size_t bytes)
{
  constexpr std::uintptr_t huge_page = std::uintptr_t{2} << 20;
  if (!block || bytes < 4 * huge_page)
    return;
  const std::uintptr_t start = reinterpret_cast<std::uintptr_t>(block);
  const std::uintptr_t begin = (start + huge_page - 1) & ~(huge_page - 1);
  const std::uintptr_t end = (start + bytes) & ~(huge_page - 1);
  if (end > begin)
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

void* malloc_on_huge_pages(std::size_t bytes)
{
  void* block = std::malloc(bytes);
  advise_huge_pages(block, bytes);
  return block;
}

void* calloc_on_huge_pages(std::size_t count, std::size_t size)
{
  void* block = std::calloc(count, size);
  advise_huge_pages(block, count * size);
  return block;
}

void* realloc_on_huge_pages(void* old_block, std::size_t bytes)
{
  void* block = std::realloc(old_block, bytes);
  advise_huge_pages(block, bytes);
  return block;
}

// One BLAS thread unless OPENBLAS_NUM_THREADS says otherwise: a second one
// gains little on these supernodes (default mesh, 0.7-0.8 s wall either way)
// and would take the other core from the DEM's OpenMP threads.  Looked up at
// run time: the reference BLAS has no such call.
void use_one_blas_thread()
{
  if (std::getenv("OPENBLAS_NUM_THREADS"))
    return;
  using SetThreads = void (*)(int);
  if (const auto set =
          reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
    set(1);
}

// Process-wide settings of the libraries under CHOLMOD; made once.
void configure_suitesparse()
{
  static std::once_flag once;
  std::call_once(once, [] {
    SuiteSparse_config.malloc_func = malloc_on_huge_pages;
    SuiteSparse_config.calloc_func = calloc_on_huge_pages;
    SuiteSparse_config.realloc_func = realloc_on_huge_pages;
    use_one_blas_thread();
  });
}

} // namespace

struct SparseCholesky::Factor
{
  // CHOLMOD reads the upper triangle of a compressed-column matrix, which is
  // the lower triangle of our compressed rows with no transpose (A symmetric).
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Upper> llt;
  std::size_t n = 0;
};

SparseCholesky::SparseCholesky()
{
  configure_suitesparse(); // before CHOLMOD allocates anything
  factor_ = std::make_unique<Factor>();
}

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
