#pragma once
// A mechanism of the granular material or its walls, whose signature only a simulation gives:
// the runs with the parameter changed by `step` minus the runs as they are, seed by seed.  Both
// sets use the same seeds and so the same packings (common random numbers): seed noise cancels
// in the difference, and only the mechanism's effect remains.  The perturbed runs may cover
// only the first seeds (`diagnosis/signature seeds`): the noise model needs more packings than
// a difference of one bed with itself does.

#include "diagnosis/mechanism.h"

#include <cmath>
#include <string>
#include <vector>

namespace beltsim::diagnosis {

// What a perturbed run changes: the parameter (a .prm path, or for size_spread the documented
// name `material/size spread`, the half-width of a uniform diameter distribution as a fraction
// of the diameter) and by how much.
struct DemPerturbation
{
  MechanismKind kind;
  std::string parameter;
  std::string unit;
  double step;
};

// The perturbation of a DEM mechanism; throws std::invalid_argument for a trace mechanism.
DemPerturbation dem_perturbation(MechanismKind kind);

class DemMechanism : public Mechanism
{
public:
  // `base` holds one PadTraces per seed, `perturbed` one for each of the first seeds (at least
  // one), sampled at the same times.
  DemMechanism(DemPerturbation perturbation, double reference, std::vector<PadTraces> base,
               std::vector<PadTraces> perturbed);

  MechanismKind kind() const override { return p_.kind; }
  std::string parameter() const override { return p_.parameter; }
  std::string unit() const override { return p_.unit; }
  double reported(double u) const override { return reference_ + u; }
  double step() const override { return p_.step; }
  // No further than three steps from the runs, either way: the response is linear between them.
  double lower() const override;
  double upper() const override { return 3.0 * std::abs(p_.step); }
  // p' = p + (u / step) (p_perturbed - p_base) of this seed, sample by sample; a seed without a
  // perturbed run takes the mean difference of those with one.
  PadTraces apply(const PadTraces& pads, std::size_t seed, double u) const override;
  std::vector<std::size_t> signature_seeds() const override;
  // The seed then takes the mean difference of the others, as a seed without a run does.
  std::unique_ptr<Mechanism> without_run(std::size_t seed) const override;

private:
  void average(); // mean_difference_ over the runs kept

  DemPerturbation p_;
  double reference_;
  std::vector<PadTraces> difference_; // p_perturbed - p_base by perturbed seed
  std::vector<bool> kept_;            // by perturbed seed: not left out
  PadTraces mean_difference_;
  std::size_t base_seeds_ = 0;
};

} // namespace beltsim::diagnosis
