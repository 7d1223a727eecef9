#include "tests/app/run_beltsim.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace beltsim::test {

nlohmann::json ProcessResult::summary() const
{
  auto end = out.find_last_not_of('\n');
  auto start = out.rfind('\n', end);
  return nlohmann::json::parse(out.substr(start == std::string::npos ? 0 : start + 1,
                                          end - (start == std::string::npos ? 0 : start + 1) + 1));
}

ProcessResult run_beltsim(const std::string& arguments, const std::string& launcher)
{
  // ctest runs tests in parallel processes: every call gets its own file.
  static int calls = 0;
  const auto err_dir = std::filesystem::current_path() / "test-output" / "stderr";
  std::filesystem::create_directories(err_dir);
  const std::string err_file =
      (err_dir / (std::to_string(::getpid()) + "-" + std::to_string(++calls) + ".txt")).string();
  const std::string command =
      launcher + " " + std::string(BELTSIM_BINARY) + " " + arguments + " 2>" + err_file;
  FILE* pipe = ::popen(command.c_str(), "r");
  ProcessResult result{-1, "", ""};
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
    result.out.append(buffer, n);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_file);
  std::ostringstream text;
  text << err.rdbuf();
  result.err = text.str();
  std::filesystem::remove(err_file);
  return result;
}

std::string fresh_directory(const std::string& name)
{
  const auto dir = std::filesystem::current_path() / "test-output" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

bool is_png(const std::string& path)
{
  // PNG specification 5.2-5.3: 8 signature bytes, then the IHDR chunk (length, type, width,
  // height as big-endian 32-bit integers).
  std::ifstream in(path, std::ios::binary);
  unsigned char b[24] = {};
  if (!in.read(reinterpret_cast<char*>(b), sizeof b))
    return false;
  const unsigned char signature[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  const auto be32 = [&](int i) {
    return (std::uint32_t(b[i]) << 24) | (b[i + 1] << 16) | (b[i + 2] << 8) | b[i + 3];
  };
  return std::equal(signature, signature + 8, b) && std::string(b + 12, b + 16) == "IHDR" &&
         be32(16) > 0 && be32(20) > 0;
}

} // namespace beltsim::test
