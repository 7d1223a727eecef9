#pragma once
// CSV recordings: a header row "time <unit>, <pad> <unit>, ..." and one row per
// sample, as beltsim's own pads.csv ("time_s,left_bottom_Pa,...") or a
// spreadsheet export ("time [ms],left bottom [kPa]").  The unit follows the
// name after "_" or in [..] or (..).

#include "recordings/pad_recording.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace beltsim::recordings {

/// One recording per pad column, in column order.  Throws RecordingError with
/// the file, line and what was expected.
std::vector<PadRecording> read_csv_recording(const std::filesystem::path& file);

/// The same on text in memory; `source` names it in errors.
std::vector<PadRecording> parse_csv_recording(std::string_view text, const std::string& source);

} // namespace beltsim::recordings
