#include "app/command_registry.h"

#include "app/belt_command.h"
#include "app/bench_command.h"
#include "app/calibrate_command.h"
#include "app/diagnose_command.h"
#include "app/rig_command.h"
#include "app/shear_command.h"
#include "app/span_command.h"
#include "app/synth_command.h"
#include "app/theory_command.h"

namespace beltsim::app {

// Registration point: one line per command.
std::vector<std::unique_ptr<Command>> make_commands()
{
  std::vector<std::unique_ptr<Command>> commands;
  commands.push_back(std::make_unique<TheoryCommand>());
  commands.push_back(std::make_unique<BenchCommand>());
  commands.push_back(std::make_unique<BeltCommand>());
  commands.push_back(std::make_unique<RigCommand>());
  commands.push_back(std::make_unique<CalibrateCommand>());
  commands.push_back(std::make_unique<ShearCommand>());
  commands.push_back(std::make_unique<SpanCommand>());
  commands.push_back(std::make_unique<SynthCommand>());
  commands.push_back(std::make_unique<DiagnoseCommand>());
  return commands;
}

} // namespace beltsim::app
