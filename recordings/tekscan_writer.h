#pragma once
// TekScan I-Scan ASCII exports as `beltsim synth` writes them: sensel pressures per frame,
// quantised as the sensor's 8-bit electronics do (counts of saturation_pressure / 255, readings
// below the noise threshold set to zero), in the format read_tekscan reads.

#include <cstddef>
#include <string>
#include <vector>

namespace beltsim::recordings {

struct TekscanMovie
{
  std::size_t rows = 0, cols = 0;
  double row_spacing = 0.0, col_spacing = 0.0; // [m]
  double seconds_per_frame = 0.0;              // [s]
  double saturation_pressure = 0.0;            // the reading of count 255 [Pa]
  int noise_threshold = 0;                     // counts below it read zero
  std::vector<std::vector<double>> frames;     // [frame][row * cols + col], pressure [Pa]
};

// 8-bit count of a pressure: round(255 p / saturation), clamped to [0, 255], 0 below the
// noise threshold.
int tekscan_count(double pressure, const TekscanMovie& movie);

// The export, pressures in kPa, line ends LF.
std::string format_tekscan(const TekscanMovie& movie);

} // namespace beltsim::recordings
