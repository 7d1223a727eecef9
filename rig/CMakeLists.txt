# rig: the paper's oscillating test rig, an application built on the DEM engine.
beltsim_plain_library(beltsim_rig SOURCES
  rig_findings.cc
  rig_geometry.cc
  rig_results.cc
  rig_simulation.cc
  side_motion.cc
)
target_link_libraries(beltsim_rig PUBLIC beltsim_dem beltsim_theory beltsim_analysis beltsim_trough
                      beltsim_trough_fill)
