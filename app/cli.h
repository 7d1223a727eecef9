#pragma once
// The command line:
//   beltsim <command> [CASE.prm] [--set "section/key=value"]... [--output DIR] [--json]
// Exit codes: 0 success, 2 bad input, 1 runtime failure.

namespace beltsim::app {

int run_cli(int argc, char** argv);

} // namespace beltsim::app
