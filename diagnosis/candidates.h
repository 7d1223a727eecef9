#pragma once
// Steps 5 and 6 of the diagnosis on the candidate mechanisms: each one's score test against the
// residual (with its signature and that signature's noise), and the partners significant besides
// the named one, in the score tests or in what a fit leaves.

#include "diagnosis/cell_estimate.h"
#include "diagnosis/cycle_cells.h"
#include "diagnosis/diagnosis_result.h"
#include "diagnosis/joint_fit.h"
#include "diagnosis/noise_frame.h"
#include "diagnosis/score_test.h"
#include "diagnosis/simulation_model.h"

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace beltsim::diagnosis {

// The entries of a - b.
std::vector<double> difference(const std::vector<double>& a, const std::vector<double>& b);

// The p-value of a score test whose recording part of the variance comes from the cycles
// themselves: the projection e'W(y_c - y_mean) of each cycle's deviation carries every
// correlation between the cells of a cycle (AR noise across bins, gain jitter across pads),
// which the whitening's diagonal recording variance leaves out.  The statistic e'r, less the
// `bias` a signature from perturbed runs has (e'r's expectation without a mismatch), is then
// t-distributed with cycles - 1 degrees of freedom.
double robust_score_p(const ProjectedFrame& frame, const Eigen::VectorXd& residual,
                      const Eigen::VectorXd& e, const CycleCells& cycles, const CellEstimate& rec,
                      double bias = 0.0);

// A candidate's score test on all cells (step 5), with its signature and that signature's noise.
struct Candidate
{
  const Mechanism* mechanism = nullptr; // the library's, or the contest's secant at its estimate
  const Mechanism* library = nullptr;
  Eigen::VectorXd signature; // projected change per unit u
  Score score;               // corrected for the signature's noise
  double reliability = 1.0;  // of the signature
  double bias = 0.0;         // of z'r / |z|, through the base runs it shares with the mean
  double explains = 0.0;     // of chi^2, by the fitted effect of the signature's signal
  double library_lm = 0.0, library_estimate = 0.0; // the library signature's score and step
  bool refined = false;                            // by the contest
};

// The score test of m against the residual on the cells `all`, corrected for its signature's
// noise; one-sided where its parameter is.
Candidate score_candidate(const Mechanism& m, const SimulationModel& model,
                          const std::vector<std::size_t>& all, const ProjectedFrame& frame,
                          const Eigen::VectorXd& residual);

// What the best candidate explains of chi^2 together with the partners significant besides it
// in the score tests (at most `partners`), each found with the signatures before it projected
// out: several effects at once can each explain less than half the excess.
double explained_with_partners(const std::vector<Candidate>& candidates, std::size_t best,
                               int partners, const Eigen::VectorXd& residual,
                               const ProjectedFrame& frame, const CycleCells& cells,
                               const CellEstimate& rec, double alpha);

// A partner of the fitted mechanisms (a sensor has several effects): the strongest besides in
// what they leave, with their own directions there projected out, so that a fitted one's
// curvature (saturation's kink) is not another's to explain.  `sim` is the model with the
// fitted effects, `cells` and `rec` the recording as their fit aligns it.
Besides besides_the_fitted(const std::vector<Candidate>& candidates,
                           const std::vector<Effect>& fitted, const SimulationModel& model,
                           const CellEstimate& sim, const std::vector<std::size_t>& all,
                           const ProjectedFrame& frame, const CycleCells& cells,
                           const CellEstimate& rec, double alpha);

} // namespace beltsim::diagnosis
