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

# The DEM on MPI ranks (dem/mpi): one executable with a plain-MPI gtest main, run by ctest under
# mpiexec on 1, 2 and 3 ranks.  Oversubscription lets 3 ranks run on a 2-core machine, where
# ranks that spin while they wait would starve each other: they yield instead.  CI runs as root,
# which OpenMPI refuses unless told.
add_executable(dem_mpi_slab_decomposition_test
  mpi/slab_decomposition_test.cc mpi/mpi_gtest_main.cc)
target_link_libraries(dem_mpi_slab_decomposition_test PRIVATE beltsim_dem_mpi GTest::gtest)
target_include_directories(dem_mpi_slab_decomposition_test PRIVATE ${PROJECT_SOURCE_DIR})
foreach(np 1 2 3)
  add_test(NAME dem_mpi_slab_decomposition_test_np${np}
    COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} ${MPIEXEC_PREFLAGS}
      $<TARGET_FILE:dem_mpi_slab_decomposition_test>)
  set_tests_properties(dem_mpi_slab_decomposition_test_np${np} PROPERTIES
    PROCESSORS ${np}
    ENVIRONMENT "OMP_NUM_THREADS=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_mpi_yield_when_idle=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endforeach()

# Restart files on ranks: written on 2 of the 3 ranks, continued on 2, 3 and 1.
add_executable(dem_mpi_restart_on_ranks_test mpi/restart_on_ranks_test.cc mpi/mpi_gtest_main.cc)
target_link_libraries(dem_mpi_restart_on_ranks_test PRIVATE beltsim_dem_mpi GTest::gtest)
target_include_directories(dem_mpi_restart_on_ranks_test PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME dem_mpi_restart_on_ranks_test
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 3 ${MPIEXEC_PREFLAGS}
    $<TARGET_FILE:dem_mpi_restart_on_ranks_test>)
set_tests_properties(dem_mpi_restart_on_ranks_test PROPERTIES
  PROCESSORS 3
  ENVIRONMENT "OMP_NUM_THREADS=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_mpi_yield_when_idle=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
