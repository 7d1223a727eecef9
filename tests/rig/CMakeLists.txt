# Unit tests of the rig's geometry, kinematics and analysis.
set(rig_tests rig_geometry side_motion rig_results rig_findings)
foreach(t ${rig_tests})
  string(REGEX REPLACE "^rig_" "" short ${t})
  beltsim_test(rig_${short}_test SOURCES ${t}_test.cc LIBS beltsim_rig)
endforeach()

beltsim_test(rig_command_test SOURCES rig_command_test.cc LIBS beltsim_run_process)
add_dependencies(rig_command_test beltsim)
beltsim_test(rig_restart_test SOURCES rig_restart_test.cc LIBS beltsim_run_process)
add_dependencies(rig_restart_test beltsim)

# The paper's findings on the three 10 mm cases.  One ctest entry for the whole executable:
# gtest_discover_tests would start one process per test and run the cases once per test.
add_executable(rig_comparison_test rig_comparison_test.cc)
target_link_libraries(rig_comparison_test PRIVATE beltsim_run_process GTest::gtest_main)
target_compile_definitions(rig_comparison_test PRIVATE BELTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(rig_comparison_test beltsim)
add_test(NAME rig_comparison COMMAND rig_comparison_test WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
set_tests_properties(rig_comparison PROPERTIES TIMEOUT 1800 ENVIRONMENT "OMP_NUM_THREADS=1")

# The rig on MPI ranks: serial, 1, 2 and 3 ranks of the shortened sand case in one suite, so that
# the serial reference runs once (tests/CMakeLists.txt, beltsim_ranks_test).
beltsim_ranks_test(rig_ranks_test SOURCE rig_ranks_test.cc TEST rig_ranks)

# Restart files of the rig on ranks: written on 2, continued on 2, 3 and serially.
beltsim_ranks_test(rig_restart_ranks_test SOURCE rig_restart_ranks_test.cc TEST rig_restart_ranks)

# A filled rig's restart as the start of runs with other materials (the diagnosis's packings).
beltsim_test(rig_packing_test SOURCES rig_packing_test.cc LIBS beltsim_rig)

# ParaView itself reads the pieces of a run on 2 ranks (where pvpython is installed).
find_program(PVPYTHON pvpython)
if(PVPYTHON)
  add_test(NAME rig_ranks_paraview
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paraview_reads_rank_pieces.sh $<TARGET_FILE:beltsim>
            ${MPIEXEC_EXECUTABLE} ${PVPYTHON} ${PROJECT_SOURCE_DIR}
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties(rig_ranks_paraview PROPERTIES TIMEOUT 600 PROCESSORS 2
    ENVIRONMENT "${beltsim_mpi_environment}")
endif()
