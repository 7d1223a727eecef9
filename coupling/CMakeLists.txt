# coupling: the FE belt and the DEM bulk solid, two-way coupled over idler spans.  Plain C++:
# the FE belt's public header keeps deal.II in fem/.
beltsim_plain_library(beltsim_coupling SOURCES
  aitken_relaxation.cc
  belt_load_sampler.cc
  belt_wall.cc
  belt_wave_motion.cc
  coarse_grained_stress.cc
  periodic_belt_field.cc
  span_simulation.cc
)
target_link_libraries(beltsim_coupling PUBLIC beltsim_dem beltsim_fem beltsim_trough beltsim_trough_fill)
