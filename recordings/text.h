#pragma once
// Line and field splitting shared by the text readers.  Exports come from
// Windows tools, so lines may end in CRLF and rows in a trailing comma; bytes
// beyond ASCII (cp1252) pass through untouched.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace beltsim::recordings {

/// The whole file; throws RecordingError (line 0) if it cannot be read.
std::string read_text_file(const std::filesystem::path& file);

/// Lines without their "\n" or "\r\n"; line i is line number i + 1.
std::vector<std::string_view> split_lines(std::string_view text);

/// Without leading and trailing spaces and tabs.
std::string_view trim(std::string_view text);

/// Comma-separated fields, trimmed; trailing empty fields (trailing commas)
/// are dropped.
std::vector<std::string_view> split_fields(std::string_view line);

/// The whole (trimmed) text as a finite number, or nullopt.
std::optional<double> parse_number(std::string_view text);

} // namespace beltsim::recordings
