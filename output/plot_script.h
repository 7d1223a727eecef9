#pragma once
// PNG plots are drawn by small matplotlib scripts (output/plots/*.py) run with
// Debian's python3, reading the HDF5/CSV files the run has already written.
// A missing matplotlib costs the pictures, never the run's other outputs: the
// failure is reported on stderr, naming the PNGs that are missing.

#include <filesystem>
#include <string>
#include <vector>

namespace beltsim::output {

/// Runs output/plots/<script> with `arguments`; the script promises to write
/// `pngs`.  Returns false, and says on stderr why and which PNGs are missing,
/// if the script failed or left one of them unwritten.
bool run_plot_script(const std::string& script, const std::vector<std::string>& arguments,
                     const std::vector<std::filesystem::path>& pngs);

} // namespace beltsim::output
