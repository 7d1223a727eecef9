# The coupled span: unit tests of its parts, and span runs (span_test.cc) against the physics
# the issue names.  The span runs share their simulations within one process, so they are one
# ctest entry.
beltsim_test(coupling_tests MPI
  SOURCES
    aitken_relaxation_test.cc
    coarse_grained_stress_test.cc
    periodic_belt_field_test.cc
  LIBS beltsim_coupling)

# All span runs in one process: the tests share them (span_test.cc).
add_executable(span_test span_test.cc)
target_link_libraries(span_test PRIVATE beltsim_run_process GTest::gtest_main)
target_include_directories(span_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(span_test PRIVATE BELTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(span_test beltsim)
# Entries that ctest can run side by side: the CI case's runs, the 1.2 m tension pair, and the
# one- and three-span boxes.
add_test(NAME coupling_span COMMAND span_test --gtest_filter=Span.*
         WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
add_test(NAME coupling_span_tension COMMAND span_test --gtest_filter=SpanTension.*
         WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
add_test(NAME coupling_span_periodicity COMMAND span_test --gtest_filter=SpanPeriodicity.*
         WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
set_tests_properties(coupling_span coupling_span_tension coupling_span_periodicity PROPERTIES
                     TIMEOUT 1800 ENVIRONMENT "OMP_NUM_THREADS=1")

# The span's measurements on MPI ranks against one process's (tests/CMakeLists.txt).
beltsim_mpi_test(coupling_ranks_test SOURCES coupling_ranks_test.cc
  LIBS beltsim_coupling beltsim_dem_mpi)

# The span on MPI ranks: serial, 1, 2 and 3 ranks of the shortened CI case in one suite, so that
# the serial reference runs once, as rig_ranks does.
beltsim_ranks_test(span_ranks_test SOURCE span_ranks_test.cc TEST coupling_span_ranks)
