#include "output/atomic_file.h"

#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace beltsim::output {

std::filesystem::path temporary_path_for(const std::filesystem::path& target)
{
  auto name = target.filename().string() + ".tmp." + std::to_string(::getpid());
  return target.parent_path() / ("." + name);
}

void write_file_atomically(const std::filesystem::path& target, std::string_view content)
{
  const auto temporary = temporary_path_for(target);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out)
      throw std::runtime_error("cannot open " + temporary.string() + " for writing");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out)
      throw std::runtime_error("failed writing " + temporary.string());
  }
  commit_temporary(temporary, target);
}

void commit_temporary(const std::filesystem::path& temporary, const std::filesystem::path& target)
{
  std::error_code error;
  std::filesystem::rename(temporary, target, error);
  if (error)
    throw std::runtime_error("cannot rename " + temporary.string() + " to " + target.string() +
                             ": " + error.message());
}

} // namespace beltsim::output
