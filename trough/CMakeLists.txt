#trough : the cross - section of the troughed belt and its fill, shared by theory, rig and fem.
beltsim_plain_library(beltsim_trough SOURCES trough_section.cc)
    target_link_libraries(beltsim_trough PUBLIC Eigen3::Eigen)
