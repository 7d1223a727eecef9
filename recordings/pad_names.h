#pragma once
// The rig's pad names (docs/rig.md): four pads, and "bottom"/"top" for the
// mean of both sides.  Recordings name their pads this way, or with
// underscores as beltsim's own pads.csv and rig.h5 do ("left_bottom").

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace beltsim::recordings {

inline constexpr std::array<std::string_view, 6> rig_pad_names = {
    {"left bottom", "left top", "right bottom", "right top", "bottom", "top"}};

/// "left bottom" for "left bottom", "left_bottom" or "Left Bottom"; nullopt for
/// anything that is not a rig pad.
std::optional<std::string> canonical_pad_name(std::string_view name);

/// As canonical_pad_name, but throws std::invalid_argument naming the valid pads.
std::string require_pad_name(std::string_view name);

/// The single pads a pad name stands for: {"left bottom", "right bottom"} for
/// "bottom", {"left top"} for "left top".  `pad` must be canonical.
std::vector<std::string> pad_sides(std::string_view pad);

/// The name in beltsim's files: "left_bottom".
std::string pad_file_key(std::string_view pad);

} // namespace beltsim::recordings
