#pragma once
// What `beltsim diagnose`'s method gives: the mismatch, where it is, the ranking, the named
// mechanism with its fit, its partners, and the validation.

#include "analysis/phase_average.h"
#include "diagnosis/global_test.h"
#include "diagnosis/located_windows.h"

#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace beltsim::diagnosis {

struct RankedMechanism
{
  std::string mechanism;
  double lm = 0.0;       // of the library signature
  double estimate = 0.0; // one Gauss-Newton step from today's model, in the parameter's units
  // A contender's score with the secant through runs at `estimate`, which ranks it, and the
  // Gauss-Newton step that secant gives; NaN for a candidate the contest did not refine.
  double contest_lm = 0.0, contest_estimate = 0.0;
};

// A mechanism besides the best (a sensor has several): its score test given the best and the
// partners found before it, with their signatures projected out too, and all fitted jointly.
struct Besides
{
  std::string mechanism;
  double lm = 0.0;
  double p_value = 1.0;       // Bonferroni over the candidates not yet fitted
  double step_estimate = 0.0; // one Gauss-Newton step, in the parameter's units
  // Fitted jointly with the best and the partners before it (each given the others), unless
  // one's CI then holds today's model; the estimates and CIs in Diagnosis and of the partners
  // before it are then the joint fit's too.
  bool fitted = false;
  std::string parameter, unit;
  static constexpr double unset = std::numeric_limits<double>::quiet_NaN();
  double estimate = unset, ci_low = unset, ci_high = unset;
  // Of its projected signature, the multiple correlation with the other fitted ones' (for a
  // pair, |cosine|).
  double collinearity = unset;
  // The held-out RMSE with the mechanisms fitted before it, without it [Pa].
  double heldout_rmse_without = unset;
};

struct Inseparable
{
  std::string a, b;
  double cosine = 0.0;
  std::string separating; // the measurement that would tell them apart
};

struct PadComparison
{
  std::string pad;
  std::vector<double> phase, recording, before, after; // phase-bin means [Pa]
};

struct Diagnosis
{
  // As the fitted simulation aligns the recording (as the simulation does when none is named);
  // the fit moved its phase by `realignment` cycles from the first alignment's.
  analysis::CycleClock recording_clock;
  double realignment = 0.0;
  int cycles = 0;        // complete cycles of the recording used
  int phase_bins = 0;    // used
  GlobalTest global;     // the omnibus chi^2
  double p_value = 1.0;  // of "no mismatch": the omnibus and the candidates' score tests
  bool mismatch = false; // p_value < alpha
  std::vector<double> z; // pad x bin cells, then drift cells
  std::vector<LocatedWindow> located;
  std::string mechanism; // a library name, "none", "unexplained" or "not_separable"
  std::string parameter, unit;
  double estimate = 0.0, ci_low = 0.0, ci_high = 0.0; // NaN unless a mechanism is named
  // The estimate from the library's signature, before the refinement with simulations at it
  // (NaN without a refinement).
  double first_estimate = 0.0;
  int refinements = 0; // secants through runs at the estimate that replaced the signature
  // The estimate's spread from the noise of the fitted signature's runs (a jackknife over
  // them), in the parameter's units; the CI holds it.  0 for an exact operator.
  double signature_sd = 0.0;
  // The fitted signature's share of its whitened square that is not its runs' noise (1 for an
  // exact operator); the fit corrects for the rest.
  double signature_reliability = 1.0;
  std::vector<RankedMechanism> ranking; // by LM, largest first
  std::vector<Inseparable> inseparable;
  std::vector<Besides> besides; // when a mechanism is named: partners in the order found
  std::vector<std::pair<std::string, double>> detection_limits; // at |z| = 3 [parameter's unit]
  // The |z| at which one candidate's score alone makes the global test reject (Bonferroni over
  // its tests, t with cycles - 1 degrees of freedom, the cycles' variance taken as the model's),
  // and the limits there: with few cycles the test is stricter than |z| = 3.
  double test_z = 3.0;
  std::vector<std::pair<std::string, double>> detection_limits_at_test;
  std::string heldout_pad;
  double heldout_rmse_before = 0.0, heldout_rmse_after = 0.0; // [Pa]
  double heldout_cycles_rmse_before = 0.0, heldout_cycles_rmse_after = 0.0;
  double heldout_pad_rmse_before = 0.0, heldout_pad_rmse_after = 0.0;
  std::vector<PadComparison> traces;
  std::string sentence; // place, physics, size and improvement
};

} // namespace beltsim::diagnosis
