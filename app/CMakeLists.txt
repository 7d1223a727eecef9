# The CLI: .prm handling (deal.II ParameterHandler) and one file per command.
add_library(beltsim_app STATIC
  bench_command.cc
  belt_command.cc
  calibrate_command.cc
  case_parameters.cc
  cli.cc
  command_registry.cc
  diagnose_command.cc
  parameters/dem_parameters.cc
  parameters/diagnosis_parameters.cc
  parameters/belt_parameters.cc
  parameters/belt_pressure_field.cc
  parameters/calibration_parameters.cc
  parameters/coupling_parameters.cc
  parameters/fill_parameters.cc
  parameters/material_parameters.cc
  parameters/pad_parameters.cc
  parameters/rig_parameters.cc
  parameters/shear_parameters.cc
  parameters/snapshot_parameters.cc
  parameters/synth_parameters.cc
  parameters/trough_parameters.cc
  rig_case.cc
  rig_run_batch.cc
  rig_run_cache.cc
  rig_command.cc
  shear_command.cc
  span_command.cc
  synth_command.cc
  theory_command.cc
  world_decomposition.cc)
target_link_libraries(beltsim_app beltsim_fem beltsim_theory beltsim_dem beltsim_dem_mpi beltsim_rig beltsim_calibration beltsim_coupling beltsim_diagnosis beltsim_recordings beltsim_output nlohmann_json::nlohmann_json)
beltsim_dealii_target(beltsim_app)

add_executable(beltsim main.cc)
target_link_libraries(beltsim beltsim_app)
beltsim_dealii_target(beltsim)
# The CLI contract names build/beltsim.
set_target_properties(beltsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
