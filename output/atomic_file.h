#pragma once
// Files are written under a temporary name in the same folder and renamed into
// place, so an interrupted run leaves either the old file or the new one,
// never a truncated one.

#include <filesystem>
#include <string_view>

namespace beltsim::output {

/// Temporary sibling of `target` used while it is being written.
std::filesystem::path temporary_path_for(const std::filesystem::path& target);

/// Writes `content` to `target` atomically (write, flush, rename).
void write_file_atomically(const std::filesystem::path& target, std::string_view content);

/// Renames a finished temporary file onto its target.
void commit_temporary(const std::filesystem::path& temporary, const std::filesystem::path& target);

} // namespace beltsim::output
