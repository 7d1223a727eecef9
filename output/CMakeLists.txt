beltsim_plain_library(beltsim_output SOURCES atomic_file.cc hdf5_file.cc plot_script.cc)
target_link_libraries(beltsim_output PUBLIC nlohmann_json::nlohmann_json PRIVATE HDF5::HDF5)
target_compile_definitions(beltsim_output PUBLIC
  BELTSIM_PLOT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/plots")
