// The three 10 mm CI cases against what their seed-to-seed spread lets them show
// (docs/validation.md, "Seed-to-seed spread of the 10 mm CI cases": seeds 49979687, 1 and 2).
// The spread is the standard deviation (SD) of the three seeds, pooled over the three materials
// (6 degrees of freedom; as a fraction of the mean, or in metres for positions).  4.3 SD is the
// 99 % prediction interval of one new packing: t(6, 0.995) sqrt(1 + 1/3).
// - The summary's quantities lie within 4.3 SD of their three-seed mean.
// - A paper finding is asserted met where every seed met it and the material's three-seed mean
//   +- 4.3 SD lies inside the paper's range.  The others (the closed peak's window, the open
//   maximum, ...) are printed, never asserted either way: 10 mm spheres do not decide them, and
//   scripts/validate_rig.sh judges them at the paper's resolution.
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
  double tolerance; // 4.3 pooled seed SD, as a fraction of the mean
};

const std::vector<Reference> references = {
    {"/particles", {{"river_sand", 2319}, {"gravel", 2228}, {"magnetite", 2525}}, 0.014},
    {"/bulk_density", {{"river_sand", 1311}, {"gravel", 1318}, {"magnetite", 1685}}, 0.014},
    {"/open_mean_pressure_Pa", {{"river_sand", 446}, {"gravel", 438}, {"magnetite", 716}}, 0.19},
    {"/closed_mean_pressure_Pa",
     {{"river_sand", 1665}, {"gravel", 1427}, {"magnetite", 2665}},
     0.14},
    {"/pads/bottom/open_mean_Pa", {{"river_sand", 656}, {"gravel", 646}, {"magnetite", 968}}, 0.35},
    {"/pads/bottom/closed_mean_Pa",
     {{"river_sand", 2206}, {"gravel", 2167}, {"magnetite", 3174}},
     0.31},
    {"/pads/top/open_mean_Pa", {{"river_sand", 380}, {"gravel", 366}, {"magnetite", 704}}, 0.42},
    {"/pads/top/closed_mean_Pa",
     {{"river_sand", 1435}, {"gravel", 1192}, {"magnetite", 3015}},
     0.32},
};

// The findings the seed spread resolves, per material.
const std::set<std::string> shared = {"open minimum at the free-surface edge",
                                      "closed mean below KH passive",
                                      "pad spectra at the drive frequency"};
std::set<std::string> with_shared(std::set<std::string> s)
{
  s.insert(shared.begin(), shared.end());
  return s;
}
const std::map<std::string, std::set<std::string>> resolved = {
    {"river_sand", with_shared({"open mean / KH active within 35 %", "top below bottom pad, open",
                                "top below bottom pad, closed"})},
    {"gravel", with_shared({"top below bottom pad, open", "top below bottom pad, closed"})},
    {"magnetite",
     with_shared({"open mean / KH active within 35 %", "closed mean below half of KH passive"})},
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
