cmake_minimum_required(VERSION 3.25)

# deal.II must set up the compiler and the cached build type before project().
find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} /usr/share/cmake/deal.II)
deal_ii_initialize_cached_variables()

project(beltsim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
set(HDF5_PREFER_PARALLEL FALSE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)

include(cmake/BeltsimTargets.cmake)

add_subdirectory(trough)
add_subdirectory(theory)
add_subdirectory(analysis)
add_subdirectory(output)
add_subdirectory(recordings)
add_subdirectory(diagnosis)
add_subdirectory(dem)
add_subdirectory(fem)
add_subdirectory(coupling)
add_subdirectory(rig)
add_subdirectory(calibration)
add_subdirectory(app)

enable_testing()
add_subdirectory(tests)
