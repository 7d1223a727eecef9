#pragma once

#include <cstddef>
#include <omp.h>

namespace beltsim::dem {

// Loops over fewer items than this run serially: for small scenes the fork/join of an OpenMP
// region costs more than the loop, and far more when the cores are shared.
constexpr std::size_t parallel_threshold = 2000;

// Threads to use for a loop over n items.
inline int threads_for(std::size_t n)
{
  return n > parallel_threshold ? omp_get_max_threads() : 1;
}

} // namespace beltsim::dem
