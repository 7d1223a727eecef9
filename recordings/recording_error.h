#pragma once
// The one error of the recordings layer: a file that cannot be read as a
// recording.  It names the file, the line (0 when the fault is not on one line,
// e.g. a missing key or HDF5 dataset) and what was expected there, so that the
// CLI can print it as is and exit with code 2 (bad input).

#include <cstddef>
#include <stdexcept>
#include <string>

namespace beltsim::recordings {

class RecordingError : public std::runtime_error
{
public:
  /// what() is "file:line: expected" (or "file: expected" for line 0).
  RecordingError(std::string file, std::size_t line, std::string expected);

  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }
  const std::string& expected() const { return expected_; }

private:
  std::string file_;
  std::size_t line_;
  std::string expected_;
};

} // namespace beltsim::recordings
