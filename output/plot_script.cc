#include "output/plot_script.h"

#include <cstdlib>
#include <iostream>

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

bool run_plot_script(const std::string& script, const std::vector<std::string>& arguments)
{
  // Debian's interpreter, not whatever python3 comes first on PATH: the
  // plotting modules are Debian packages (python3-matplotlib, python3-h5py).
  std::string command = "MPLBACKEND=Agg /usr/bin/python3 " +
                        shell_quote(std::string(BELTSIM_PLOT_DIR) + "/" + script);
  for (const auto& argument : arguments)
    command += " " + shell_quote(argument);
  command += " 1>&2";
  if (std::system(command.c_str()) != 0) {
    std::cerr << "beltsim: warning: plot script " << script << " failed; the PNG is missing\n";
    return false;
  }
  return true;
}

} // namespace beltsim::output
