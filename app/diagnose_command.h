#pragma once
// `beltsim diagnose CASE.prm --recording "PAD=FILE"...`: where the rig simulation of CASE and
// the pad recordings differ, which physics the simulation leaves out, its fitted size with a
// confidence interval, and how much the fit improves on held-out data (docs/diagnosis.md).

#include "app/command.h"
#include "app/parameters/diagnosis_parameters.h"
#include "app/rig_case.h"
#include "app/rig_run_batch.h"
#include "app/rig_run_cache.h"
#include "diagnosis/diagnosis.h"

#include <map>
#include <memory>

namespace beltsim::app {

class DiagnoseCommand : public Command
{
public:
  std::string name() const override { return "diagnose"; }
  std::string summary() const override
  {
    return "compare the rig simulation with pad recordings: locate, name, fit and validate the "
           "physics left out";
  }
  void declare_parameters(dealii::ParameterHandler& prm) const override;
  void parse_parameters(dealii::ParameterHandler& prm) override;
  nlohmann::json run(const RunContext& context) override;
  // Each simulation whole on one rank (RigRunBatch): the result is the serial one.
  bool runs_on_ranks() const override { return true; }

private:
  // The steps of run(), in order.
  void simulate();                // seeds, and perturbed runs per DEM mechanism
  diagnosis::Diagnosis analyse(); // the method on the traces
  // Runs of the signature seeds with the chosen mechanism's parameter at `value`, its estimate
  // (diagnosis::Refinement).
  std::unique_ptr<diagnosis::Mechanism> refine(const diagnosis::Mechanism& chosen, double value);
  // The packing a run of mechanism `kind` with packing seed number `seed` starts from.
  PackingSource packing_of(diagnosis::MechanismKind kind, int seed) const;
  // A run's progress label, with the rank that runs it.
  std::string label(const std::string& what) const;
  // What defines a run besides the case, for the run cache: `run`, or the change of `parameter`
  // (in its units) on seed number `seed`'s packing or fill.
  std::string describe(const std::string& run) const;
  std::string describe_change(const std::string& parameter, double change,
                              diagnosis::MechanismKind kind, int seed) const;
  // Adds a run that `description` defines to the batch, read from the run cache if it holds it.
  void add_run(std::string description, std::string* keep, RigRunBatch::Run simulate);
  void count(const RigRun& run); // simulated or reused
  nlohmann::json summarise(const diagnosis::Diagnosis& d) const;
  void report(const diagnosis::Diagnosis& d) const; // stdout
  void write(const RunContext& context, const nlohmann::json& summary,
             const diagnosis::Diagnosis& d) const; // JSON, Markdown, PNG

  RigCase case_;
  DiagnosisParameters diagnosis_;
  double frequency_ = 0.0;

  int rank_ = 0, ranks_ = 1;
  RigRunBatch batch_{0, 1};
  std::string case_text_; // the case's parameters without subsection diagnosis
  RigRunCache cache_{{}, {}, 1};

  // Set by simulate().
  std::vector<std::string> pads_; // recorded pads, canonical
  int cycles_ = 0;                // simulated per run
  std::vector<diagnosis::PadTraces> base_;
  std::vector<std::string> packings_; // the base runs' filled rigs, by seed (PackingSource)
  std::map<diagnosis::MechanismKind, std::vector<diagnosis::PadTraces>> perturbed_;
  analysis::CycleClock clock_;
  int simulations_ = 0; // runs simulated
  int reused_ = 0;      // runs read from the run cache
  double start_ = 0.0;  // steady-clock seconds at the start of run()
};

} // namespace beltsim::app
