#pragma once

#include "app/command.h"

#include <memory>
#include <vector>

namespace beltsim::app {

/// Every command the CLI knows, in the order `beltsim --help` lists them.
std::vector<std::unique_ptr<Command>> make_commands();

} // namespace beltsim::app
