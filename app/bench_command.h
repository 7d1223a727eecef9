#pragma once
// `beltsim bench`: DEM throughput on the LIGGGHTS reference case `box`
// (../shared/bench/liggghts/in.box), reported as particle-steps per second of
// the timed block, to compare with `run-box.sh` on the same machine.

#include "app/command.h"
#include "dem/bench/box_benchmark.h"

namespace beltsim::app {

class BenchCommand : public Command
{
public:
  std::string name() const override { return "bench"; }
  std::string summary() const override
  {
    return "DEM throughput on the LIGGGHTS box case (17,820 spheres): particle-steps/s";
  }
  void declare_parameters(dealii::ParameterHandler& prm) const override;
  void parse_parameters(dealii::ParameterHandler& prm) override;
  nlohmann::json run(const RunContext& context) override;
  bool runs_on_ranks() const override { return true; }

private:
  dem::BoxBenchmarkSettings settings_{};
};

} // namespace beltsim::app
