// The paper's findings (Section 5, Table 3) on the three 10 mm CI cases.  The Krause-Hettler
// pressures they are compared with use the bulk density the DEM fill reached
// (kh_*_dem_density_Pa), so that theory and DEM carry the same mass (docs/validation.md).  The
// cases run once for the whole executable (SetUpTestSuite), which is why CMake registers it as one
// ctest entry.
#include "tests/app/run_beltsim.h"

#include <algorithm>
#include <cmath>
#include <future>
#include <gtest/gtest.h>
#include <iostream>
#include <map>
#include <set>
#include <string>

namespace beltsim::test {
namespace {

const std::vector<std::string> materials = {"river_sand", "gravel", "magnetite"};

// Findings these CI cases (calibrated 10 mm spheres, poured fill) do not reproduce: the magnetite
// open maximum of 1.5-1.7 kPa (at 25-45 mm) in every run so far.  docs/validation.md records the
// numbers.  It is not loosened to pass: the test asserts that it is still not met, so a change
// that reproduces it fails here until the list and the record are updated.
const std::set<std::pair<std::string, std::string>> not_reproduced = {{"magnetite", "open max"}};

// Asserts `met` for a finding, or its absence for a listed deviation.
void expect_finding(const std::string& material, const std::string& finding, bool met,
                    const std::string& numbers)
{
  if (not_reproduced.count({material, finding})) {
    std::cout << "not reproduced (docs/validation.md): " << material << ", " << finding << ": "
              << numbers << std::endl;
    EXPECT_FALSE(met) << material << ", " << finding
                      << " is now reproduced: update not_reproduced and docs/validation.md ("
                      << numbers << ")";
  } else {
    EXPECT_TRUE(met) << material << ", " << finding << ": " << numbers;
  }
}

std::string numbers(const std::string& what, double value, const std::string& bound)
{
  return what + " = " + std::to_string(value) + ", required " + bound;
}

class RigComparison : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    // Three single-threaded runs side by side use two cores better than three runs in turn:
    // scenes of ~2,500 particles gain little from a second thread.
    std::map<std::string, std::future<ProcessResult>> runs;
    for (const auto& m : materials) {
      const std::string dir = fresh_directory("rig_comparison_" + m);
      runs[m] = std::async(std::launch::async, [m, dir] {
        return run_beltsim("rig " BELTSIM_SOURCE_DIR "/cases/rig_" + m +
                           ".prm --set threads=1 --json --output " + dir);
      });
    }
    for (auto& [m, run] : runs) {
      const ProcessResult r = run.get();
      if (r.exit_code != 0) {
        std::cerr << r.err;
        continue;
      }
      results()[m] = r.summary();
      std::cout << m << ": " << r.out << std::endl; // the numbers, for the test log
    }
  }

  static std::map<std::string, nlohmann::json>& results()
  {
    static std::map<std::string, nlohmann::json> r;
    return r;
  }

  static const nlohmann::json& result(const std::string& m)
  {
    const auto it = results().find(m);
    if (it == results().end())
      throw std::runtime_error("rig case " + m + " failed to run");
    return it->second;
  }
};

TEST_F(RigComparison, OpenStateMaximumLiesInThePapersRange)
{
  for (const auto& m : materials) {
    const double p = result(m)["open_max_pressure_Pa"];
    expect_finding(m, "open max", p >= 500.0 && p <= 1200.0,
                   numbers("open max [Pa]", p, "500-1200"));
  }
}

TEST_F(RigComparison, OpenStateMeanWithin35PercentOfKrauseHettlerActive)
{
  for (const auto& m : materials) {
    const auto& r = result(m);
    // The wedge at the bulk density the fill reached: the same mass per length as the DEM.
    const double ratio =
        double(r["open_mean_pressure_Pa"]) / double(r["kh_active_pressure_dem_density_Pa"]);
    expect_finding(m, "open mean", std::abs(ratio - 1.0) <= 0.35,
                   numbers("open mean / KH active", ratio, "0.65-1.35"));
  }
}

TEST_F(RigComparison, ClosedStateMeanBelowKrauseHettlerPassive)
{
  for (const auto& m : materials) {
    const auto& r = result(m);
    const double ratio =
        double(r["closed_mean_pressure_Pa"]) / double(r["kh_passive_pressure_dem_density_Pa"]);
    expect_finding(m, "closed mean", ratio < 1.0,
                   numbers("closed mean / KH passive", ratio, "< 1"));
  }
  // "significantly lower for magnetite": at most half of the passive wedge.
  const auto& r = result("magnetite");
  const double ratio =
      double(r["closed_mean_pressure_Pa"]) / double(r["kh_passive_pressure_dem_density_Pa"]);
  expect_finding("magnetite", "closed mean clearly below", ratio < 0.5,
                 numbers("closed mean / KH passive", ratio, "< 0.5"));
}

// The closed profile of 10 mm spheres in 10 mm bins is a broad hump from about 0.025 to 0.095 m,
// and which bin holds its maximum is not resolved: for river sand it moved from 0.055 m to
// 0.035 m and 0.075 m between runs that differ only in floating-point rounding or the time step,
// and for gravel and magnetite likewise (docs/validation.md).  So this test asserts the part of
// the finding that is resolved, that the peak is not at the junction, and prints the peak bin;
// the 0.04-0.06 m window is checked by the full-resolution runs (scripts/validate_rig.sh).
TEST_F(RigComparison, ClosedStatePeakLiesAwayFromTheJunction)
{
  for (const auto& m : materials) {
    const auto& r = result(m);
    const double d = r["closed_peak_distance_m"], f = r["closed_peak_fraction"];
    std::cout << m << ": closed peak bin at " << d << " m (" << 100.0 * f
              << " % of L); the paper: 0.04-0.06 m (30-45 %), not resolved at 10 mm" << std::endl;
    const std::vector<double> p = r["closed_profile_Pa"];
    const double junction = p.front(), peak = *std::max_element(p.begin(), p.end());
    expect_finding(m, "closed peak away from the junction", d >= 0.02 && junction < 0.5 * peak,
                   numbers("closed peak [m]", d, ">= 0.02, with the 0-10 mm bin below half of it (" +
                                                   std::to_string(junction / peak) + ")"));
  }
}

TEST_F(RigComparison, OpenProfileHighestTowardsTheJunctionLowestAtTheEdge)
{
  for (const auto& m : materials) {
    const auto& r = result(m);
    const std::vector<double> x = r["profile_distance_m"], p = r["open_profile_Pa"];
    std::size_t n = 0; // bins on the loaded side
    while (n < x.size() && x[n] < 0.13)
      ++n;
    ASSERT_GT(n, 2u);
    const auto begin = p.begin(), end = p.begin() + n;
    const double peak = x[std::max_element(begin, end) - begin];
    expect_finding(m, "open peak in the lower half", peak < 0.065,
                   numbers("open peak [m]", peak, "< 0.065"));
    const double lowest = x[std::min_element(begin, end) - begin];
    expect_finding(m, "open minimum at the edge", lowest == x[n - 1],
                   numbers("open minimum [m]", lowest, "= " + std::to_string(x[n - 1])));
  }
}

TEST_F(RigComparison, BottomPadReadsMoreThanTopPadInBothStates)
{
  for (const auto& m : materials) {
    const auto& pads = result(m)["pads"];
    for (const std::string state : {"open", "closed"}) {
      const double bottom = pads["bottom"][state + "_mean_Pa"],
                   top = pads["top"][state + "_mean_Pa"];
      expect_finding(m, "bottom above top " + state, bottom > top,
                     numbers("bottom / top pad", bottom / top, "> 1"));
    }
  }
}

TEST_F(RigComparison, PadTracesOscillateAtTheDriveFrequency)
{
  for (const auto& m : materials) {
    const auto& r = result(m);
    // Spectral resolution: one over the averaged duration.
    const double resolution = 2.5 / double(r["cycles_used"]);
    for (const auto& [name, pad] : r["pads"].items()) {
      const double f = pad["dominant_frequency_Hz"];
      expect_finding(m, "pad frequency", std::abs(f - 2.5) < 0.5 * resolution,
                     numbers(name + " spectral peak [Hz]", f, "2.5"));
    }
  }
}

} // namespace
} // namespace beltsim::test
