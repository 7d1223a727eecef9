# Tests of the recordings layer (docs/recordings.md).
beltsim_test(recordings_units_test SOURCES units_test.cc LIBS beltsim_recordings)
beltsim_test(recordings_pad_names_test SOURCES pad_names_test.cc LIBS beltsim_recordings)
beltsim_test(recordings_tekscan_reader_test SOURCES tekscan_reader_test.cc LIBS beltsim_recordings)
beltsim_test(recordings_csv_recording_reader_test SOURCES csv_recording_reader_test.cc
  LIBS beltsim_recordings)
beltsim_test(recordings_rig_h5_recording_test SOURCES rig_h5_recording_test.cc
  LIBS beltsim_recordings)
beltsim_test(recordings_fuzz_corpus_test SOURCES fuzz_corpus_test.cc LIBS beltsim_recordings)
add_subdirectory(fuzz)
