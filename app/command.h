#pragma once
// One `beltsim <command>`.  The CLI declares the command's parameters, reads
// the case file and --set overrides into them, lets the command parse and
// validate them (before anything is written), and only then runs it.

#include <deal.II/base/parameter_handler.h>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

// deal.II's exported flags carry -std=c++17; beltsim_dealii_target() appends
// -std=c++20 after them.  This fails the build if that ever stops working.
static_assert(__cplusplus >= 202002L, "targets using deal.II must compile as C++20");

namespace beltsim::app {

struct RunContext
{
  std::filesystem::path output_dir; ///< everything the run writes goes here
  int rank = 0;                     ///< MPI rank of this process; only rank 0 writes and prints
  int ranks = 1;                    ///< MPI ranks of the run (mpirun -np)
};

class Command
{
public:
  virtual ~Command() = default;

  virtual std::string name() const = 0;
  virtual std::string summary() const = 0;

  virtual void declare_parameters(dealii::ParameterHandler& prm) const = 0;

  /// Reads and validates the parameters; throws InputError on bad input.
  virtual void parse_parameters(dealii::ParameterHandler& prm) = 0;

  /// Runs the command, prints its human-readable report to stdout and returns
  /// the JSON summary (SI units, angles in degrees).
  virtual nlohmann::json run(const RunContext& context) = 0;

  /// Whether the command splits its work over MPI ranks; the others refuse more than one.
  virtual bool runs_on_ranks() const { return false; }
};

} // namespace beltsim::app
