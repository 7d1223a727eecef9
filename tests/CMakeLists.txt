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
