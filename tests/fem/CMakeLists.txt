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
    trough_geometry_test.cc
  LIBS beltsim_fem beltsim_theory)
