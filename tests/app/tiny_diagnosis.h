#pragma once
// The cheapest rig a diagnosis runs on, for the tests of how `beltsim diagnose` runs (ranks,
// run cache), not of what it finds: about 300 particles of 20 mm at 10 Hz, seconds per run;
// 3 seeds, 2 signature seeds, one DEM mechanism (5 runs).

#include "tests/app/run_beltsim.h"

#include <stdexcept>
#include <string>

namespace beltsim::test {

inline const std::string tiny_rig = BELTSIM_SOURCE_DIR
    "/cases/rig_river_sand.prm --set threads=1 --set \"material/particle diameter=0.02\" "
    "--set rig/frequency=10 --set \"fill/settle time=0.05\" --set \"fill/resettle time=0.02\" "
    "--set measurement/cycles=10 ";
inline const std::string tiny_diagnosis =
    "--set diagnosis/seeds=3 --set \"diagnosis/signature "
    "seeds=2\" --set \"diagnosis/mechanisms=end_wall_friction, "
    "sensor_gain, rig_compliance\" ";

// `synth` of the tiny rig with a 10 % gain error, into test-output/`name`; returns the
// --recording options of its four pads.
inline std::string tiny_recordings(const std::string& name)
{
  const std::string dir = fresh_directory(name);
  const ProcessResult s = run_beltsim("synth " + tiny_rig +
                                      "--set synth/effect=sensor_gain --set \"synth/effect "
                                      "size=1.1\" --json --output " +
                                      dir);
  if (s.exit_code != 0)
    throw std::runtime_error("synth failed:\n" + s.err);
  std::string list;
  for (const char* pad : {"left bottom", "left top", "right bottom", "right top"})
    list += std::string(" --recording \"") + pad + "=" +
            s.summary()["files"][pad].get<std::string>() + "\"";
  return list + " ";
}

} // namespace beltsim::test
