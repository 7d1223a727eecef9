#include "app/cli.h"

#include "app/case_parameters.h"
#include "app/command_registry.h"
#include "app/input_error.h"
#include "dem/system/domain_decomposition.h"
#include "dem/system/interrupt.h"
#include "output/atomic_file.h"

#include <chrono>
#include <ctime>
#include <iostream>
#include <mpi.h>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace beltsim::app {
namespace {

constexpr int exit_success = 0;
constexpr int exit_runtime_failure = 1;
constexpr int exit_bad_input = 2;
constexpr int exit_interrupted = 130; // 128 + SIGINT, as shells report it

struct Arguments
{
  std::string command;
  std::optional<std::filesystem::path> case_file;
  std::vector<std::string> overrides;
  std::vector<std::string> recordings; // --recording "PAD=FILE" (beltsim diagnose)
  std::optional<std::filesystem::path> output_dir;
  bool json = false;
  bool help = false;
  bool check = false;
};

const char* usage =
    "usage: beltsim <command> [CASE.prm] [--set \"section/key=value\"]... [--output DIR] [--json]\n"
    "       beltsim <command> [CASE.prm] [--set ...]... --check\n"
    "       beltsim <command> --help\n";

Arguments parse_arguments(const std::vector<std::string>& args)
{
  Arguments parsed;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const auto value = [&](const std::string& option) {
      if (i + 1 >= args.size())
        throw InputError(option + " needs a value");
      return args[++i];
    };
    if (arg == "--help" || arg == "-h")
      parsed.help = true;
    else if (arg == "--json")
      parsed.json = true;
    else if (arg == "--check")
      parsed.check = true;
    else if (arg == "--set")
      parsed.overrides.push_back(value(arg));
    else if (arg.rfind("--set=", 0) == 0)
      parsed.overrides.push_back(arg.substr(6));
    else if (arg == "--recording")
      parsed.recordings.push_back(value(arg));
    else if (arg.rfind("--recording=", 0) == 0)
      parsed.recordings.push_back(arg.substr(12));
    else if (arg == "--output")
      parsed.output_dir = value(arg);
    else if (arg.rfind("--output=", 0) == 0)
      parsed.output_dir = arg.substr(9);
    else if (arg.rfind("-", 0) == 0)
      throw InputError("unknown option '" + arg + "'\n" + usage);
    else if (parsed.command.empty())
      parsed.command = arg;
    else if (!parsed.case_file)
      parsed.case_file = arg;
    else
      throw InputError("unexpected argument '" + arg + "': only one case file is read\n" + usage);
  }
  return parsed;
}

std::string timestamp()
{
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y%m%d-%H%M%S", std::localtime(&now));
  return buffer;
}

// Default: out/<command>-<timestamp>, with a suffix if that already exists so
// that no earlier run is ever overwritten by accident.
std::filesystem::path make_output_dir(const Arguments& args)
{
  std::filesystem::path dir;
  if (args.output_dir) {
    dir = *args.output_dir;
  } else {
    const auto base = std::filesystem::path("out") / (args.command + "-" + timestamp());
    dir = base;
    for (int n = 2; std::filesystem::exists(dir); ++n)
      dir = base.string() + "-" + std::to_string(n);
  }
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error)
    throw InputError("--output: cannot create directory " + dir.string() + ": " + error.message());
  return dir;
}

// Rank 0 makes the output directory and tells the other ranks its name, or why it could not:
// then every rank fails alike instead of the others waiting for a name that never comes.
std::filesystem::path shared_output_dir(const Arguments& args, int rank)
{
  std::string text;
  long failed = 0;
  if (rank == 0) {
    try {
      text = make_output_dir(args).string();
    } catch (const InputError& error) {
      text = error.what();
      failed = 1;
    }
  }
  long header[2] = {failed, static_cast<long>(text.size())};
  MPI_Bcast(header, 2, MPI_LONG, 0, MPI_COMM_WORLD);
  text.resize(static_cast<std::size_t>(header[1]));
  MPI_Bcast(text.data(), static_cast<int>(header[1]), MPI_CHAR, 0, MPI_COMM_WORLD);
  if (header[0] != 0)
    throw InputError(text);
  return text;
}

void print_general_help(const std::vector<std::unique_ptr<Command>>& commands)
{
  std::cout << usage << "\ncommands:\n";
  for (const auto& command : commands)
    std::cout << "  " << command->name() << ": " << command->summary() << "\n";
  std::cout << "\nOptions:\n"
               "  --set \"a/b/key=value\"  override a parameter (repeatable; same validation as "
               "the file)\n"
               "  --output DIR           folder for every output (default out/<command>-<time>)\n"
               "  --json                 print a one-line JSON summary as the last line of stdout\n"
               "  --check                validate the case and the overrides, run nothing, write "
               "nothing\n"
               "\nUnits are SI; angles are in degrees. Parameters of each command:\n";
  for (const auto& command : commands)
    std::cout << "\n[" << command->name() << "]\n" << CaseParameters(*command).help();
}

int run(const std::vector<std::string>& argv)
{
  auto commands = make_commands();
  const Arguments args = parse_arguments(argv);
  if (args.command.empty()) {
    if (args.help) {
      print_general_help(commands);
      return exit_success;
    }
    throw InputError(std::string("no command given\n") + usage);
  }
  Command* command = nullptr;
  for (auto& candidate : commands)
    if (candidate->name() == args.command)
      command = candidate.get();
  if (command == nullptr)
    throw InputError("unknown command '" + args.command + "' (beltsim --help lists them)");

  CaseParameters parameters(*command);
  if (args.help) {
    std::cout << "beltsim " << command->name() << ": " << command->summary() << "\n"
              << usage << "\nParameters (units in brackets, angles in degrees):\n"
              << parameters.help();
    return exit_success;
  }
  // `beltsim bench box`: a bare name (no .prm) selects a built-in case of a
  // command that declares a top-level `case` entry.
  if (args.case_file && args.case_file->extension() != ".prm" && parameters.declares("case"))
    parameters.apply_override("case=" + args.case_file->string());
  else if (args.case_file)
    parameters.read_file(*args.case_file);
  for (const auto& assignment : args.overrides)
    parameters.apply_override(assignment);
  if (!args.recordings.empty()) {
    if (!parameters.declares("diagnosis/recordings"))
      throw InputError("--recording is an option of beltsim diagnose");
    std::string list;
    for (const auto& r : args.recordings)
      list += (list.empty() ? "" : "; ") + r;
    parameters.apply_override("diagnosis/recordings=" + list);
  }
  command->parse_parameters(parameters.handler());
  if (args.check) {
    std::cout << "beltsim " << command->name() << ": "
              << (args.case_file ? args.case_file->string() : std::string("the defaults"))
              << " is valid\n";
    return exit_success;
  }

  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  if (ranks > 1 && !command->runs_on_ranks())
    throw InputError("beltsim " + command->name() + " runs on one MPI rank, not " +
                     std::to_string(ranks) +
                     " (on ranks: beltsim bench, beltsim diagnose, beltsim rig, beltsim span)");

  // Only now, with the input known good, is anything written, by rank 0 alone.
  const RunContext context{shared_output_dir(args, rank), rank, ranks};
  if (rank == 0)
    output::write_file_atomically(context.output_dir / "parameters.prm", parameters.as_prm());
  nlohmann::json summary = command->run(context);
  summary["command"] = command->name();
  summary["output_dir"] = context.output_dir.string();
  if (args.json && rank == 0)
    std::cout << summary.dump() << std::endl;
  // An interrupted run has written what it measured, but scripts must not take it as complete;
  // nor a run that did not reach its answer (a coupled span that did not converge).
  if (dem::InterruptGuard::requested())
    return exit_interrupted;
  return summary.value("converged", true) ? exit_success : exit_runtime_failure;
}

} // namespace

int run_cli(int argc, char** argv)
{
  try {
    return run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const InputError& error) {
    std::cerr << "beltsim: bad input: " << error.what() << "\n";
    return exit_bad_input;
  } catch (const dem::TooManyRanks& error) {
    std::cerr << "beltsim: bad input: " << error.what() << "\n";
    return exit_bad_input;
  } catch (const std::exception& error) {
    // A scene that cannot stop half-way throws when interrupted (dem::Interrupted).
    std::cerr << "beltsim: error: " << error.what() << "\n";
    return dem::InterruptGuard::requested() ? exit_interrupted : exit_runtime_failure;
  }
}

} // namespace beltsim::app
