# dem: the particle engine.  Depends only on Eigen, the C++ standard library and OpenMP.
beltsim_plain_library(beltsim_dem SOURCES
  bench/box_benchmark.cc
  contact/contact_model.cc
  core/adaptive_partition.cc
  contact/hertz_mindlin.cc
  contact/linear_spring_dashpot.cc
  contact/restitution.cc
  contact/rolling_resistance.cc
  materials/material_table.cc
  neighbour/linked_cells.cc
  neighbour/verlet_list.cc
  particles/lammps_dump.cc
  particles/lattice_insertion.cc
  particles/particle_store.cc
  particles/random_insertion.cc
  particles/size_distribution.cc
  sensors/contact_monitor.cc
  sensors/load_profile.cc
  sensors/pressure_pad.cc
  sensors/sensor.cc
  system/coefficient_table.cc
  system/dem_system.cc
  system/force_buffers.cc
  system/particle_contacts.cc
  system/interrupt.cc
  system/restart.cc
  system/run_control.cc
  system/time_step_check.cc
  system/velocity_verlet.cc
  system/wall_contacts.cc
  walls/mesh_candidates.cc
  walls/mesh_contact.cc
  walls/mesh_motion.cc
  walls/stl_reader.cc
  walls/triangle_mesh.cc
  walls/wall_kinematics.cc
  walls/wall_loads.cc
  walls/wall_set.cc
)
target_link_libraries(beltsim_dem PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)

# dem/mpi: the domain decomposition on MPI (dem/system/domain_decomposition.h), in a library of
# its own so that beltsim_dem stays free of MPI.
find_package(MPI REQUIRED COMPONENTS CXX)
beltsim_plain_library(beltsim_dem_mpi SOURCES
  mpi/halo_exchange.cc
  mpi/neighbour_exchange.cc
  mpi/particle_migration.cc
  mpi/slab_balance.cc
  mpi/slab_decomposition.cc
)
target_link_libraries(beltsim_dem_mpi PUBLIC beltsim_dem MPI::MPI_CXX)
