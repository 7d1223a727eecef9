#pragma once
// `beltsim synth CASE.prm --set ... --output DIR`: pad recordings, one TekScan ASCII export per
// pad, of a hidden truth that differs from CASE in one or more effects, generated unlike the
// analysis: other packings, a finer time step, white and AR(1) sensel noise, gain jitter between
// cycles, 8-bit quantisation with a noise threshold.  With `synth/effect size = auto` an effect
// is concealed: alone, it raises the global RMSE against a run of CASE by only
// `synth/concealed rise`.

#include "app/command.h"
#include "app/parameters/synth_parameters.h"
#include "app/rig_case.h"

namespace beltsim::app {

class SynthCommand : public Command
{
public:
  std::string name() const override { return "synth"; }
  std::string summary() const override
  {
    return "TekScan pad recordings of a hidden-truth rig run with concealed effects";
  }
  void declare_parameters(dealii::ParameterHandler& prm) const override;
  void parse_parameters(dealii::ParameterHandler& prm) override;
  nlohmann::json run(const RunContext& context) override;

private:
  // A sensor or rig-drive operator at size u, applied to the truth's traces.
  struct Operator
  {
    const diagnosis::Mechanism* mechanism;
    double u;
  };
  // The pads' frame means and their 8-bit sensel frames, with the operators applied in turn.
  struct Recording
  {
    std::vector<std::vector<double>> pad_means; // [pad][frame], read back from the counts [Pa]
    std::vector<std::vector<std::vector<double>>> sensels; // [pad][frame][sensel] [Pa]
  };
  Recording record(const RigRun& truth, const std::vector<Operator>& operators,
                   double full_scale) const;
  // Rise of the RMSE of the recorded pad means against `reference` with the operators.
  double rmse_rise(const RigRun& truth, const RigRun& reference,
                   const std::vector<Operator>& operators, double full_scale) const;
  // The internal coordinate u of `value` of operator `op`'s parameter; throws InputError when it
  // lies outside the operator's range.
  static double coordinate_of(const diagnosis::Mechanism& op, double value);

  RigCase case_;
  SynthParameters synth_;
};

} // namespace beltsim::app
