#pragma once
// TekScan I-Scan ASCII exports (.asf/.csv), one file per pad: header lines
// "KEY value [unit]" read by key name, "ASCII_DATA @@", then "Frame N" blocks
// of ROWS lines of COLS comma-separated sensel pressures ("B": blank sensel).
// docs/recordings.md lists what is accepted and what is an error.

#include "recordings/pad_recording.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace beltsim::recordings {

/// Reads `file` as the recording of rig pad `pad` (a canonical pad name).
/// The pressure of a frame is the mean over its live (non-blank) sensels.
/// Throws RecordingError with the file, line and what was expected.
PadRecording read_tekscan(const std::filesystem::path& file, const std::string& pad);

/// The same on text in memory; `source` names it in errors.
PadRecording parse_tekscan(std::string_view text, const std::string& source,
                           const std::string& pad);

} // namespace beltsim::recordings
