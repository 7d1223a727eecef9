# fem: the deal.II belt span.  Only belt_span.cc and belt_span_output.cc include
# deal.II (about 20 s each to compile); the rest is plain C++ with Eigen.
add_library(beltsim_fem STATIC
  belt_loads.cc
  belt_material.cc
  belt_span.cc
  belt_span_output.cc
  field_sampler.cc
  idler_supports.cc
  pressure_field.cc
  sparse_cholesky.cc
  trough_geometry.cc)
beltsim_dealii_target(beltsim_fem)
# Plain signature only: deal_ii_setup_target() used it on this target.
target_link_libraries(beltsim_fem Eigen3::Eigen cholmod beltsim_trough beltsim_atomic_file)
