include(GoogleTest)

# A gtest main that starts MPI (and so PETSc) once for the whole executable.
add_library(beltsim_mpi_test_main STATIC mpi_test_main.cc)
target_link_libraries(beltsim_mpi_test_main GTest::gtest)
beltsim_dealii_target(beltsim_mpi_test_main)

# beltsim_test(name SOURCES ... LIBS ... [MPI]): one gtest executable.
# MPI selects the MPI-initialising main; otherwise GTest::gtest_main is used.
function(beltsim_test name)
  cmake_parse_arguments(ARG "MPI" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  if(ARG_MPI)
    target_link_libraries(${name} ${ARG_LIBS} beltsim_mpi_test_main GTest::gtest)
  else()
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  endif()
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    BELTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BELTSIM_BINARY="$<TARGET_FILE:beltsim>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
    PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2")
endfunction()

# MPI tests: oversubscription lets 3 ranks run on a 2-core machine, where ranks that spin while
# they wait would starve each other: they yield instead.  CI runs as root, which OpenMPI refuses
# unless told.
set(beltsim_mpi_environment "OMP_NUM_THREADS=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_mpi_yield_when_idle=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# beltsim_mpi_test(name SOURCES ... LIBS ...): one gtest executable with the DEM's plain-MPI main,
# run by ctest under mpiexec on 1, 2 and 3 ranks (name_np1, _np2, _np3).
function(beltsim_mpi_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} ${PROJECT_SOURCE_DIR}/tests/dem/mpi/mpi_gtest_main.cc)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  foreach(np 1 2 3)
    add_test(NAME ${name}_np${np}
      COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} ${MPIEXEC_PREFLAGS}
        $<TARGET_FILE:${name}>)
    set_tests_properties(${name}_np${np} PROPERTIES PROCESSORS ${np}
      ENVIRONMENT "${beltsim_mpi_environment}")
  endforeach()
endfunction()

# beltsim_ranks_test(name SOURCE file TEST ctest_name): a gtest executable that runs beltsim
# serially and starts mpiexec itself (tests/app/runs_on_ranks.h), one ctest entry.
function(beltsim_ranks_test name)
  cmake_parse_arguments(ARG "" "SOURCE;TEST" "" ${ARGN})
  add_executable(${name} ${ARG_SOURCE})
  target_link_libraries(${name} PRIVATE beltsim_run_process GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE BELTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BELTSIM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(${name} beltsim)
  add_test(NAME ${ARG_TEST} COMMAND ${name} WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties(${ARG_TEST} PROPERTIES TIMEOUT 900 PROCESSORS 2
    ENVIRONMENT "${beltsim_mpi_environment}")
endfunction()

add_subdirectory(theory)
add_subdirectory(analysis)
add_subdirectory(app)
add_subdirectory(dem)
add_subdirectory(fem)
add_subdirectory(calibration)
add_subdirectory(rig)
add_subdirectory(trough)
add_subdirectory(coupling)
add_subdirectory(output)
add_subdirectory(recordings)
add_subdirectory(diagnosis)
