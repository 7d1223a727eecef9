# The DEM fill of a trough (trough/trough_fill).
beltsim_test(trough_fill_test SOURCES trough_fill_test.cc LIBS beltsim_trough_fill)
