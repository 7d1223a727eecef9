#pragma once
// What every recording reader returns: one pad's pressure over time, in SI,
// with what the source says about the sensor where it says anything.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace beltsim::recordings {

/// A pressure-mapping sensor's geometry and limits (TekScan exports carry them;
/// CSV and rig.h5 do not).
struct SensorInfo
{
  std::size_t rows = 0, cols = 0;
  std::optional<double> row_spacing, col_spacing; // [m]
  std::optional<double> sensel_area;              // [m^2]
  std::optional<double> noise_threshold;          // raw counts, as exported
  std::optional<double> saturation_pressure;      // [Pa]
  std::size_t blank_sensels = 0;                  // `B` entries over all frames
  long long first_frame = 0;                      // the number of the first frame
};

struct PadRecording
{
  std::string pad;              // a rig pad name ("left bottom", ..., "bottom", "top")
  std::string source;           // the file it was read from
  std::vector<double> time;     // [s], strictly increasing
  std::vector<double> pressure; // [Pa], one per time
  std::optional<SensorInfo> sensor;
};

} // namespace beltsim::recordings
