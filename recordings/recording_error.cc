#include "recordings/recording_error.h"

namespace beltsim::recordings {

namespace {

std::string location(const std::string& file, std::size_t line)
{
  return line == 0 ? file : file + ":" + std::to_string(line);
}

} // namespace

RecordingError::RecordingError(std::string file, std::size_t line, std::string expected)
    : std::runtime_error(location(file, line) + ": " + expected), file_(std::move(file)),
      line_(line), expected_(std::move(expected))
{
}

} // namespace beltsim::recordings
