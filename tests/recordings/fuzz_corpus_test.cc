// Replays the fuzz corpora (tests/recordings/fuzz/corpus/<parser>/) through the
// parsers with the normal build, so that CI needs no clang: every input must
// parse or raise RecordingError, never anything else.
#include "recordings/csv_recording_reader.h"
#include "recordings/recording_error.h"
#include "recordings/tekscan_reader.h"
#include "recordings/text.h"

#include <filesystem>
#include <functional>
#include <gtest/gtest.h>

namespace beltsim::recordings {
namespace {

std::size_t replay(const std::string& parser, const std::function<void(std::string_view)>& parse)
{
  std::size_t inputs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(
           BELTSIM_SOURCE_DIR "/tests/recordings/fuzz/corpus/" + parser)) {
    const std::string text = read_text_file(entry.path());
    try {
      parse(text);
    } catch (const RecordingError&) {
    }
    ++inputs;
  }
  return inputs;
}

TEST(FuzzCorpus, TekscanInputsParseOrRaiseRecordingError)
{
  EXPECT_GT(replay("tekscan", [](std::string_view t) { parse_tekscan(t, "corpus", "top"); }), 0u);
}

TEST(FuzzCorpus, CsvInputsParseOrRaiseRecordingError)
{
  EXPECT_GT(replay("csv", [](std::string_view t) { parse_csv_recording(t, "corpus"); }), 0u);
}

} // namespace
} // namespace beltsim::recordings
