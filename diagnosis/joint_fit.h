#pragma once
// Several mechanisms at once (a real sensor has several effects): the named one and the
// partners found besides it, each fitted given the others until none moves, with intervals that
// hold what the others' uncertainty adds (docs/diagnosis.md, step 6).

#include "diagnosis/mechanism_fit.h"
#include "diagnosis/simulation_model.h"

#include <Eigen/Dense>
#include <functional>
#include <vector>

namespace beltsim::diagnosis {

// A mechanism at a fitted size.  The mechanism must outlive every model given it.
struct Effect
{
  const Mechanism* mechanism;
  double u;
};

// The model's seeds with every effect applied in the order of the rig: the granular material,
// then the drive, then the sensor (the order of MechanismKind).
SimulationModel jointly_applied(std::vector<Effect> effects, const SimulationModel& model);

// The simulation in which the mechanism of effects[fitted] is fitted, the others fixed at their
// sizes in the order of the rig: those before it on the seeds (`with`), those after it on every
// trace it gives (`followed_by`).
SimulationModel given_all_but(const std::vector<Effect>& effects, std::size_t fitted,
                              const SimulationModel& model);

// Fits a mechanism on the training cells with `given` as the simulation (fitted effects
// applied), with its interval or only the estimate, and gives its projected change per unit u
// there.
using ConditionalFit =
    std::function<MechanismFit(const Mechanism&, const SimulationModel& given, bool interval)>;
using ProjectedSignature =
    std::function<Eigen::VectorXd(const Mechanism&, const SimulationModel& given)>;

struct JointFit
{
  std::vector<MechanismFit> fits; // in the order of the mechanisms
  // Of each projected signature (given the others), its multiple correlation R with the
  // others' (for two, |cosine|): its conditional interval widens by 1 / sqrt(1 - R^2) to the
  // joint one of the linearised model.
  std::vector<double> collinearity;
  int sweeps = 0; // of the alternating fits
};

// Fits each mechanism in turn given the others at their estimates, the newest first and the
// first last, from `start`, until a sweep moves none by more than a thousandth of its step (at
// most 50 sweeps; the alternation converges by R^2 a sweep).  Each interval is widened for the
// others' uncertainty, then for its signature runs' noise (widen_for_signature_noise).
JointFit fit_jointly(const std::vector<const Mechanism*>& mechanisms,
                     const std::vector<double>& start, const SimulationModel& model,
                     const ConditionalFit& fit, const ProjectedSignature& signature);

} // namespace beltsim::diagnosis
