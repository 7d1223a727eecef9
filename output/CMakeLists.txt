# The output layer: files of runs, kept out of the physics cores (dem/ has no I/O libraries).
# Atomic writes are a std-only library of their own, so that fem/ writes its VTU through them
# without depending on the DEM, HDF5 or JSON.
beltsim_plain_library(beltsim_atomic_file SOURCES atomic_file.cc)
beltsim_plain_library(beltsim_output SOURCES
  dem_snapshots.cc
  hdf5_file.cc
  hdf5_reader.cc
  plot_script.cc
  pvd_collection.cc
  sensor_series.cc
  vtu_file.cc
)
target_link_libraries(beltsim_output PUBLIC beltsim_atomic_file beltsim_dem nlohmann_json::nlohmann_json
  PRIVATE HDF5::HDF5)
target_compile_definitions(beltsim_output PUBLIC
  BELTSIM_PLOT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/plots")
