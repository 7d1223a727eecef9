#Tests of the output layer.
beltsim_test(output_vtu_file_test SOURCES vtu_file_test.cc LIBS beltsim_output)
    beltsim_test(output_dem_snapshots_test SOURCES dem_snapshots_test.cc LIBS beltsim_output)
