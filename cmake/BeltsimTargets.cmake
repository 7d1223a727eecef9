# Helpers that give every beltsim target the same language level and flags.
#
# deal_ii_initialize_cached_variables() empties CMAKE_CXX_FLAGS_RELEASE, so the
# optimisation flags of targets without deal.II are set here.  Targets with
# deal.II get deal.II's flags (which include -std=c++17); -std=c++20 is appended
# after them so that the last flag, and hence C++20, wins.

# deal.II's flags carry -g; debug info in every deal.II translation unit
# slows the build and is not needed in Release.
string(REPLACE " -g " " " DEAL_II_CXX_FLAGS " ${DEAL_II_CXX_FLAGS} ")

add_library(beltsim_compile_options INTERFACE)
target_compile_options(beltsim_compile_options INTERFACE
  -Wall -Wextra
  # No errno from sqrt and friends: the force loops then use the bare instructions.
  $<$<CONFIG:Release>:-O3 -march=native -fno-math-errno -DNDEBUG>
  $<$<CONFIG:Debug>:-O0 -g>)

# beltsim_plain_library(name SOURCES ...): a library without deal.II.
function(beltsim_plain_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC beltsim_compile_options)
endfunction()

# beltsim_dealii_target(name): deal.II flags and libraries, then C++20 on top.
# deal_ii_setup_target() uses the plain target_link_libraries() signature, so
# every further link of such a target must use the plain signature too.
function(beltsim_dealii_target name)
  deal_ii_setup_target(${name})
  target_compile_options(${name} PUBLIC -std=c++20)
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
endfunction()
