#trough : the cross - section of the troughed belt and its fill, shared by theory, rig and fem.
beltsim_plain_library(beltsim_trough SOURCES trough_section.cc)
    target_link_libraries(beltsim_trough PUBLIC Eigen3::Eigen)
# The DEM fill of a trough, shared by the rig and the coupled span: apart from the geometry so
# that theory and fem need no DEM.
beltsim_plain_library(beltsim_trough_fill SOURCES trough_fill.cc)
target_link_libraries(beltsim_trough_fill PUBLIC beltsim_dem beltsim_trough)
