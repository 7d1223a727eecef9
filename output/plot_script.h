#pragma once
// PNG plots are drawn by small matplotlib scripts (output/plots/*.py) run with
// Debian's python3, reading the HDF5/CSV files the run has already written.
// A missing matplotlib costs the picture, never the run.

#include <filesystem>
#include <string>
#include <vector>

namespace beltsim::output {

/// Runs output/plots/<script> with `arguments`; returns false (and warns on
/// stderr) if the plot could not be drawn.
bool run_plot_script(const std::string& script, const std::vector<std::string>& arguments);

} // namespace beltsim::output
