#include "app/bench_command.h"

#include "app/case_parameters.h"
#include "app/input_error.h"
#include "app/parameters/dem_parameters.h"
#include "app/world_decomposition.h"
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
  dem::BoxBenchmarkSettings settings = settings_;
  settings.make_decomposition = world_decomposition(context);
  const bool report = context.rank == 0;
  const dem::BoxBenchmarkResult r = dem::run_box_benchmark(settings, report ? &std::cerr : nullptr);
  nlohmann::json summary = {{"case", "box"},
                            {"particles", r.particles},
                            {"threads", r.threads},
                            {"ranks", r.ranks},
                            {"timed_steps", r.timed_steps},
                            {"timed_seconds", r.timed_seconds},
                            {"particle_steps_per_s", r.particle_steps_per_s},
                            {"kinetic_energy_J", r.kinetic_energy},
                            {"halo_fraction", r.halo_fraction},
                            {"communication_seconds_per_step", r.communication_seconds_per_step}};
  if (!report)
    return summary;
  char line[320];
  std::snprintf(line, sizeof line,
                "bench box: %zu particles, %d ranks x %d threads, %ld steps in %.2f s: %.3e "
                "particle-steps/s (halo %.1f%%, communication %.1f us/step)\n",
                r.particles, r.ranks, r.threads, r.timed_steps, r.timed_seconds,
                r.particle_steps_per_s, 100.0 * r.halo_fraction,
                1e6 * r.communication_seconds_per_step);
  std::cout << line;
  output::write_file_atomically(context.output_dir / "bench.json", summary.dump(2) + "\n");
  return summary;
}

} // namespace beltsim::app
