# Tests of the DEM engine, one executable per concept, named like the file under test.
set(dem_tests
  core/adaptive_partition
  particles/size_distribution
  particles/random_insertion
  particles/lammps_dump
  contact/restitution
  contact/hertz_mindlin
  contact/linear_spring_dashpot
  contact/tangential_spring
  contact/rolling_resistance
  contact/sjkr_cohesion
  system/velocity_verlet
  system/particle_contacts
  system/dem_system
  system/restart
  system/run_control
  system/force_buffers
  system/wall_contacts
  system/contact_power
  walls/triangle_mesh
  walls/mesh_contact
  walls/wall_kinematics
  walls/wall_loads
  sensors/pressure_pad
  sensors/load_profile
  sensors/contact_monitor
  bench/box_benchmark
)
foreach(t ${dem_tests})
  string(REPLACE "/" "_" name "dem_${t}_test")
  beltsim_test(${name} SOURCES ${t}_test.cc LIBS beltsim_dem)
endforeach()

# The DEM on MPI ranks (dem/mpi), under mpiexec on 1, 2 and 3 ranks (tests/CMakeLists.txt).
beltsim_mpi_test(dem_mpi_slab_decomposition_test SOURCES mpi/slab_decomposition_test.cc
  LIBS beltsim_dem_mpi)

# Restart files on ranks: written on 2 of the 3 ranks, continued on 2, 3 and 1 (needs 3 ranks).
add_executable(dem_mpi_restart_on_ranks_test mpi/restart_on_ranks_test.cc mpi/mpi_gtest_main.cc)
target_link_libraries(dem_mpi_restart_on_ranks_test PRIVATE beltsim_dem_mpi GTest::gtest)
target_include_directories(dem_mpi_restart_on_ranks_test PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME dem_mpi_restart_on_ranks_test
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 3 ${MPIEXEC_PREFLAGS}
    $<TARGET_FILE:dem_mpi_restart_on_ranks_test>)
set_tests_properties(dem_mpi_restart_on_ranks_test PROPERTIES PROCESSORS 3
  ENVIRONMENT "${beltsim_mpi_environment}")
