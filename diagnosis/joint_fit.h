#pragma once
// Two mechanisms at once (a real sensor has several effects): the named one and the partner
// found besides it, each fitted given the other until neither moves, with intervals that hold
// what the other's uncertainty adds (docs/diagnosis.md, step 6).

#include "diagnosis/mechanism_fit.h"
#include "diagnosis/simulation_model.h"

#include <Eigen/Dense>
#include <functional>

namespace beltsim::diagnosis {

// Fits a mechanism on the training cells with `given` as the simulation (a fitted effect
// applied to its seeds), and gives its projected change per unit u there.
using ConditionalFit = std::function<MechanismFit(const Mechanism&, const SimulationModel& given)>;
using ProjectedSignature =
    std::function<Eigen::VectorXd(const Mechanism&, const SimulationModel& given)>;

struct JointFit
{
  MechanismFit first, second;
  // Of the two projected signatures, each given the other: the conditional intervals widen by
  // 1 / sqrt(1 - cosine^2) to the joint ones of the linearised model.
  double cosine = 0.0;
  int sweeps = 0; // of the alternating fits
};

// Alternately fits `second` given `first` at its estimate and `first` given `second`, from
// first_u, until a sweep moves neither by more than a thousandth of its step (at most 50
// sweeps; the alternation converges by cosine^2 a sweep).  Each interval is widened for the
// other's uncertainty, then for its signature runs' noise (widen_for_signature_noise).
JointFit fit_jointly(const Mechanism& first, double first_u, const Mechanism& second,
                     const SimulationModel& model, const ConditionalFit& fit,
                     const ProjectedSignature& signature);

// The model's seeds with both mechanisms applied in the order of the rig: the granular
// material, then the drive, then the sensor (the order of MechanismKind).  `a` and `b` must
// outlive it.
SimulationModel jointly_applied(const Mechanism& a, double u_a, const Mechanism& b, double u_b,
                                const SimulationModel& model);

} // namespace beltsim::diagnosis
