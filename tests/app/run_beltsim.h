#pragma once
// Runs the beltsim executable as a user would, capturing exit code and output.

#include <nlohmann/json.hpp>
#include <string>

namespace beltsim::test {

struct ProcessResult
{
  int exit_code;
  std::string out;
  std::string err;
  /// The one-line JSON summary: the last line of stdout.
  nlohmann::json summary() const;
};

/// `arguments` is appended to the binary's path as a shell command line; `launcher`, if given,
/// goes before it (e.g. `timeout --preserve-status -s INT 5` to press Ctrl-C after 5 s).
ProcessResult run_beltsim(const std::string& arguments, const std::string& launcher = "");

/// A fresh, empty folder under the test's working directory.
std::string fresh_directory(const std::string& name);

/// Whether `path` is a PNG image: the signature, then an image header of non-zero size.
bool is_png(const std::string& path);

} // namespace beltsim::test
