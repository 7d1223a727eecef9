#include "app/bench_command.h"

#include "app/case_parameters.h"
#include "app/input_error.h"
#include "app/parameters/dem_parameters.h"
#include "output/atomic_file.h"

#include <cstdio>
#include <iostream>

namespace beltsim::app {

void BenchCommand::declare_parameters(dealii::ParameterHandler& prm) const
{
  using dealii::Patterns::Integer;
  DemParameters::declare_threads(prm);
  prm.declare_entry("case", "box", dealii::Patterns::Selection("box"),
                    "Benchmark case: box = ../shared/bench/liggghts/in.box.");
  declare_quantity(prm, "settle steps", "60000", Integer(0), "-",
                   "Steps before the timed block (in.box: 60000).");
  declare_quantity(prm, "timed steps", "20000", Integer(1), "-",
                   "Steps of the timed block (in.box: 20000).");
}

void BenchCommand::parse_parameters(dealii::ParameterHandler& prm)
{
  settings_.threads = prm.get_integer("threads");
  settings_.settle_steps = prm.get_integer("settle steps");
  settings_.timed_steps = prm.get_integer("timed steps");
  if (prm.get("case") != "box")
    throw InputError("bench: unknown case " + prm.get("case"));
}

nlohmann::json BenchCommand::run(const RunContext& context)
{
  const dem::BoxBenchmarkResult r = dem::run_box_benchmark(settings_, &std::cerr);
  char line[256];
  std::snprintf(line, sizeof line,
                "bench box: %zu particles, %d threads, %ld steps in %.2f s: %.3e "
                "particle-steps/s\n",
                r.particles, r.threads, r.timed_steps, r.timed_seconds, r.particle_steps_per_s);
  std::cout << line;
  nlohmann::json summary = {{"case", "box"},
                            {"particles", r.particles},
                            {"threads", r.threads},
                            {"timed_steps", r.timed_steps},
                            {"timed_seconds", r.timed_seconds},
                            {"particle_steps_per_s", r.particle_steps_per_s},
                            {"kinetic_energy_J", r.kinetic_energy}};
  output::write_file_atomically(context.output_dir / "bench.json", summary.dump(2) + "\n");
  return summary;
}

} // namespace beltsim::app
