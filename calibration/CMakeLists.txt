# Calibration of DEM materials (angle of repose, internal friction): an application of the DEM, so
# it depends on dem/ only (no deal.II, no I/O libraries).
beltsim_plain_library(beltsim_calibration SOURCES
  heap_slope.cc
  internal_friction.cc
  lifted_cylinder_test.cc
  periodic_shear_test.cc
  repose_calibration.cc
  two_target_calibration.cc)
target_link_libraries(beltsim_calibration PUBLIC beltsim_dem)
