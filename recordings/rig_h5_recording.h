#pragma once
// beltsim's own rig.h5 (app/rig_command.cc): /pads/<pad>/time and
// /pads/<pad>/pressure for each pad, units in "unit" attributes.

#include "recordings/pad_recording.h"

#include <filesystem>
#include <vector>

namespace beltsim::recordings {

/// Every rig pad the file holds, in the order of rig_pad_names.  Throws
/// RecordingError (line 0) naming the dataset that is missing or inconsistent.
std::vector<PadRecording> read_rig_h5(const std::filesystem::path& file);

} // namespace beltsim::recordings
