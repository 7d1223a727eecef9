# One executable for all fem tests: only fem/ itself includes deal.II, so these
# sources compile quickly; MPI because the library pulls in deal.II and PETSc.
beltsim_test(fem_tests MPI
  SOURCES
    belt_loads_test.cc
    belt_material_test.cc
    belt_span_coupling_test.cc
    belt_span_test.cc
    belt_span_trough_test.cc
    idler_supports_test.cc
    pressure_field_test.cc
    trough_geometry_test.cc
  LIBS beltsim_fem beltsim_theory)

# Timings for docs/fem.md; built on request only (cmake --build ... --target belt_span_benchmark).
add_executable(belt_span_benchmark EXCLUDE_FROM_ALL belt_span_benchmark.cc)
target_link_libraries(belt_span_benchmark beltsim_fem)
beltsim_dealii_target(belt_span_benchmark)
# The wing-rotation study of docs/fem.md, also on request only.
add_executable(belt_wing_rotation_study EXCLUDE_FROM_ALL belt_wing_rotation_study.cc)
target_link_libraries(belt_wing_rotation_study beltsim_fem)
beltsim_dealii_target(belt_wing_rotation_study)

# `beltsim belt` end to end (runs the binary like tests/app/cli_test).
# beltsim_output writes the pressure-field input files.
beltsim_test(belt_command_test SOURCES belt_command_test.cc LIBS beltsim_run_process beltsim_output)
add_dependencies(belt_command_test beltsim)
