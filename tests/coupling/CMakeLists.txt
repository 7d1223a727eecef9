# The coupled span: unit tests of its parts, and span runs (span_test.cc) against the physics
# the issue names.  The span runs share their simulations within one process, so they are one
# ctest entry.
beltsim_test(coupling_tests MPI
  SOURCES
    aitken_relaxation_test.cc
    coarse_grained_stress_test.cc
    periodic_belt_field_test.cc
  LIBS beltsim_coupling)
