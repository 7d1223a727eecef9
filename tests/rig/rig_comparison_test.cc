// The three 10 mm CI cases against what their seed-to-seed spread lets them show
// (docs/validation.md, "Seed-to-seed spread of the 10 mm CI cases": seeds 49979687, 1 and 2).
// - The summary's quantities lie within 3 standard deviations of their three-seed mean; the
//   deviation is pooled over the three materials as a fraction of the mean.
// - A paper finding is asserted met where the material's three-seed mean +- 3 standard
//   deviations lies inside the paper's range.  The others (the closed peak's window for all,
//   magnetite's open maximum, ...) are printed, never asserted either way: 10 mm spheres do not
//   decide them, and scripts/validate_rig.sh judges them at the paper's resolution.
// The cases run once for the whole executable (SetUpTestSuite), which is why CMake registers it
// as one ctest entry.
#include "tests/app/run_beltsim.h"

#include <future>
#include <gtest/gtest.h>
#include <iostream>
#include <map>
#include <set>
#include <string>

namespace beltsim::test {
namespace {

const std::vector<std::string> materials = {"river_sand", "gravel", "magnetite"};

struct Reference
{
  const char* pointer; // into the JSON summary
  std::map<std::string, double> mean;
  double tolerance; // 3 x the pooled seed standard deviation, as a fraction of the mean
};

const std::vector<Reference> references = {
    {"/particles", {{"river_sand", 2319}, {"gravel", 2228}, {"magnetite", 2525}}, 0.010},
    {"/bulk_density", {{"river_sand", 1311}, {"gravel", 1318}, {"magnetite", 1685}}, 0.010},
    {"/open_mean_pressure_Pa", {{"river_sand", 446}, {"gravel", 438}, {"magnetite", 716}}, 0.13},
    {"/closed_mean_pressure_Pa",
     {{"river_sand", 1665}, {"gravel", 1427}, {"magnetite", 2665}},
     0.10},
    {"/pads/bottom/open_mean_Pa", {{"river_sand", 656}, {"gravel", 646}, {"magnetite", 968}}, 0.25},
    {"/pads/bottom/closed_mean_Pa",
     {{"river_sand", 2206}, {"gravel", 2167}, {"magnetite", 3174}},
     0.22},
    {"/pads/top/open_mean_Pa", {{"river_sand", 380}, {"gravel", 366}, {"magnetite", 704}}, 0.30},
    {"/pads/top/closed_mean_Pa",
     {{"river_sand", 1435}, {"gravel", 1192}, {"magnetite", 3015}},
     0.22},
};

// The findings whose three-seed band lies inside the paper's range, per material.
const std::set<std::string> shared = {"open minimum at the free-surface edge",
                                      "closed mean below KH passive",
                                      "pad spectra at the drive frequency"};
std::set<std::string> with_shared(std::set<std::string> s)
{
  s.insert(shared.begin(), shared.end());
  return s;
}
const std::map<std::string, std::set<std::string>> resolved = {
    {"river_sand", with_shared({"open max in 0.5-1.2 kPa", "open mean / KH active within 35 %",
                                "open peak in the lower half", "top below bottom pad, open",
                                "top below bottom pad, closed"})},
    {"gravel", with_shared({"open max in 0.5-1.2 kPa", "top below bottom pad, open",
                            "top below bottom pad, closed"})},
    {"magnetite", with_shared({"open mean / KH active within 35 %", "open peak in the lower half",
                               "closed mean below half of KH passive"})},
};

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

TEST_F(RigComparison, QuantitiesLieWithinTheSeedSpread)
{
  for (const auto& m : materials)
    for (const Reference& ref : references) {
      const double expected = ref.mean.at(m);
      EXPECT_NEAR(result(m).at(nlohmann::json::json_pointer(ref.pointer)).get<double>(), expected,
                  ref.tolerance * expected)
          << m << " " << ref.pointer;
    }
}

TEST_F(RigComparison, FindingsTheSeedSpreadResolvesAreMet)
{
  for (const auto& m : materials) {
    std::set<std::string> reported;
    for (const auto& f : result(m)["findings"]) {
      const std::string name = f["name"];
      reported.insert(name);
      const bool asserted = resolved.at(m).count(name) > 0;
      std::cout << m << ": " << name << ": " << f["value"] << " (the paper: " << f["low"] << " to "
                << f["high"] << " " << f["unit"] << "), met " << f["met"]
                << (asserted ? "" : "; not resolved at 10 mm, not asserted") << std::endl;
      if (asserted)
        EXPECT_TRUE(f["met"].get<bool>()) << m << ", " << name << ": " << f.dump();
    }
    for (const auto& name : resolved.at(m))
      EXPECT_TRUE(reported.count(name)) << m << " does not report '" << name << "'";
  }
}

} // namespace
} // namespace beltsim::test
