#pragma once
// The rig restart tests' case (rig_restart_test.cc, rig_restart_ranks_test.cc) and a file's bytes.

#include <fstream>
#include <sstream>
#include <string>

namespace beltsim::test {

// 10 mm sand, a short fill, 10 Hz cycles of 5,000 steps = 100 pad samples of 1 ms each, so the
// half-way restart falls on a pad sample boundary.  The fill has not settled: a moving bed tests
// the continuation harder.
inline const std::string short_rig =
    "rig " BELTSIM_SOURCE_DIR "/cases/rig_river_sand.prm --set threads=1 "
    "--set \"fill/settle time=0.04\" --set \"fill/resettle time=0.02\" "
    "--set rig/frequency=10 --set \"dem/time step=2e-5\" "
    "--set \"measurement/discarded cycles=0\" --json ";

inline std::string read(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

} // namespace beltsim::test
