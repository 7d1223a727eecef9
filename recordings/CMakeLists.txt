# Measured recordings for `beltsim diagnose`: TekScan exports, CSV, rig.h5 (docs/recordings.md).
beltsim_plain_library(beltsim_recordings SOURCES
  csv_recording_reader.cc
  pad_names.cc
  recording_error.cc
  rig_h5_recording.cc
  tekscan_reader.cc
  tekscan_writer.cc
  text.cc
  units.cc
)
# beltsim_output for its HDF5 reader (rig.h5); nothing of deal.II.
target_link_libraries(beltsim_recordings PUBLIC beltsim_output)
