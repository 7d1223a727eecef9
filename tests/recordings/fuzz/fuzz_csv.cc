// libFuzzer target: any bytes either parse as a CSV recording or raise
// RecordingError; anything else is a bug.
#include "recordings/csv_recording_reader.h"
#include "recordings/recording_error.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  try {
    beltsim::recordings::parse_csv_recording(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz");
  } catch (const beltsim::recordings::RecordingError&) {
  }
  return 0;
}
