#include "recordings/tekscan_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace beltsim::recordings {

int tekscan_count(double pressure, const TekscanMovie& movie)
{
  const long c = std::lround(255.0 * pressure / movie.saturation_pressure);
  const int count = static_cast<int>(std::clamp(c, 0L, 255L));
  return count < movie.noise_threshold ? 0 : count;
}

std::string format_tekscan(const TekscanMovie& movie)
{
  std::string out;
  char line[128];
  const auto add = [&](const char* format, auto... values) {
    std::snprintf(line, sizeof line, format, values...);
    out += line;
  };
  add("DATA_TYPE MOVIE\nVERSION 7.60\nHARDWARE beltsim synth\nSENSOR_TYPE 5051\n");
  add("ROWS %zu\nCOLS %zu\n", movie.rows, movie.cols);
  add("ROW_SPACING %.6g mm\nCOL_SPACING %.6g mm\n", movie.row_spacing * 1e3,
      movie.col_spacing * 1e3);
  add("SENSEL_AREA %.6g mm2\n", movie.row_spacing * movie.col_spacing * 1e6);
  add("NOISE_THRESHOLD %d\nSECONDS_PER_FRAME %.9g\n", movie.noise_threshold,
      movie.seconds_per_frame);
  add("SATURATION_PRESSURE %.6g\nUNITS kPa\n", movie.saturation_pressure * 1e-3);
  add("START_FRAME 1\nEND_FRAME %zu\nASCII_DATA @@\n", movie.frames.size());
  const double kpa_per_count = movie.saturation_pressure / 255.0 * 1e-3;
  for (std::size_t f = 0; f < movie.frames.size(); ++f) {
    add("\nFrame %zu\n", f + 1);
    for (std::size_t r = 0; r < movie.rows; ++r) {
      for (std::size_t c = 0; c < movie.cols; ++c) {
        const int count = tekscan_count(movie.frames[f][r * movie.cols + c], movie);
        add(c + 1 < movie.cols ? "%.6g," : "%.6g\n", count * kpa_per_count);
      }
    }
  }
  out += "@@\n";
  return out;
}

} // namespace beltsim::recordings
