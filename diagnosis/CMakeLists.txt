# diagnosis: recordings against simulations, mechanism by mechanism (docs/diagnosis.md).  The
# standard library and Eigen only: it works on plain traces, so its tests need no DEM.
beltsim_plain_library(beltsim_diagnosis SOURCES
  alignment.cc
  candidates.cc
  cell_estimate.cc
  cycle_cells.cc
  dem_mechanism.cc
  diagnosis.cc
  distributions.cc
  global_test.cc
  joint_fit.cc
  located_windows.cc
  mechanism.cc
  mechanism_fit.cc
  named_fit.cc
  noise_frame.cc
  score_test.cc
  simulation_model.cc
  trace_mechanisms.cc
)
target_link_libraries(beltsim_diagnosis PUBLIC beltsim_analysis Eigen3::Eigen)
# GCC 12.2's SLP vectoriser miscompiles small Eigen expressions at -O3 -march=native (AVX-512):
# diagnosis_score_test_test's projection returned a wrong vector, and passed with
# -fno-tree-slp-vectorize or -mno-avx512f.  The diagnosis costs milliseconds; it does without.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(beltsim_diagnosis PUBLIC -fno-tree-slp-vectorize)
endif()
