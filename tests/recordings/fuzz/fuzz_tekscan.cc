// libFuzzer target: any bytes either parse as a TekScan export or raise
// RecordingError; anything else (a crash, another exception, a sanitizer
// report) is a bug.
#include "recordings/recording_error.h"
#include "recordings/tekscan_reader.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  try {
    beltsim::recordings::parse_tekscan(std::string_view(reinterpret_cast<const char*>(data), size),
                                       "fuzz", "left bottom");
  } catch (const beltsim::recordings::RecordingError&) {
  }
  return 0;
}
