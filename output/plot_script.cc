#include "output/plot_script.h"

#include <cstdlib>
#include <iostream>
#include <sys/wait.h>

namespace beltsim::output {
namespace {

std::string shell_quote(const std::string& s)
{
  std::string quoted = "'";
  for (const char c : s)
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

} // namespace

bool run_plot_script(const std::string& script, const std::vector<std::string>& arguments,
                     const std::vector<std::filesystem::path>& pngs)
{
  // A picture left by an earlier run into the same folder must not pass for this run's.
  for (const auto& png : pngs)
    std::filesystem::remove(png);
  // Debian's interpreter, not whatever python3 comes first on PATH: the
  // plotting modules are Debian packages (python3-matplotlib, python3-h5py).
  std::string command = "MPLBACKEND=Agg /usr/bin/python3 " +
                        shell_quote(std::string(BELTSIM_PLOT_DIR) + "/" + script);
  for (const auto& argument : arguments)
    command += " " + shell_quote(argument);
  command += " 1>&2";
  const int status = std::system(command.c_str());
  std::string missing;
  for (const auto& png : pngs)
    if (!std::filesystem::exists(png))
      missing += (missing.empty() ? "" : ", ") + png.filename().string();
  if (status == 0 && missing.empty())
    return true;
  // The scripts' exit code when the run stopped before anything it draws (figure_file.py).
  constexpr int nothing_to_plot = 3;
  if (status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == nothing_to_plot) {
    std::cerr << "beltsim: plot skipped: " << script
              << " has nothing to draw yet; the other outputs are complete.\n";
    return false;
  }
  std::cerr << "beltsim: plot failed: " << script;
  if (status == -1 || !WIFEXITED(status))
    std::cerr << " could not be run";
  else if (WEXITSTATUS(status) != 0)
    std::cerr << " exited with code " << WEXITSTATUS(status);
  std::cerr << "; not written: " << (missing.empty() ? "none" : missing)
            << ".  The other outputs are complete.  The plots need /usr/bin/python3 with "
               "matplotlib and h5py (scripts/install-deps.sh installs them).\n";
  return false;
}

} // namespace beltsim::output
