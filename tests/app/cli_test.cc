// The CLI contract: commands, --set, --json, --output, exit codes and messages.
#include "tests/app/run_beltsim.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>

using beltsim::test::fresh_directory;
using beltsim::test::is_png;
using beltsim::test::run_beltsim;

namespace {

const std::string cases = std::string(BELTSIM_SOURCE_DIR) + "/cases/";

} // namespace

TEST(Cli, TheoryCasesReproduceTable1ThroughTheCli)
{
  struct Expected
  {
    const char* file;
    double theta_a, theta_p; // Table 1 [deg]
  };
  for (const auto& e : {Expected{"river_sand", 65, 42}, Expected{"gravel", 56, 38},
                        Expected{"magnetite", 70, 40}}) {
    const auto dir = fresh_directory(std::string("theory_") + e.file);
    const auto run =
        run_beltsim("theory " + cases + "theory_" + e.file + ".prm --json --output " + dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto summary = run.summary();
    EXPECT_NEAR(summary["theta_a_deg"].get<double>(), e.theta_a, 1.0) << e.file;
    EXPECT_NEAR(summary["theta_p_deg"].get<double>(), e.theta_p, 1.0) << e.file;
    for (const char* file : {"summary.json", "parameters.prm", "theory.h5", "trial_wedges.csv"})
      EXPECT_TRUE(std::filesystem::exists(dir + "/" + file)) << file;
    EXPECT_TRUE(is_png(dir + "/trial_wedges.png")) << run.err; // the install step's matplotlib
  }
}

// Without a working matplotlib the run keeps its other outputs and exit code, and says which
// picture is missing and why.  A matplotlib that fails to import stands in for a missing one.
TEST(Cli, APlotFailureNamesTheMissingPngAndKeepsTheOtherOutputs)
{
  const auto dir = fresh_directory("plot_failure");
  std::filesystem::create_directories(dir + "/python/matplotlib");
  std::ofstream(dir + "/python/matplotlib/__init__.py") << "raise ImportError('no matplotlib')\n";
  const auto run =
      run_beltsim("theory --json --output " + dir + "/out", "env PYTHONPATH=" + dir + "/python");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("plot failed: plot_theory.py exited with code 1; not written: "
                         "trial_wedges.png"),
            std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("matplotlib"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/trial_wedges.png"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/summary.json"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/theory.h5"));
}

TEST(Cli, JsonSummaryIsTheLastLineAndCarriesTheContractKeys)
{
  const auto run = run_beltsim("theory --json --output " + fresh_directory("keys"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto summary = run.summary();
  for (const char* key :
       {"theta_a_deg", "theta_p_deg", "active_force_N_per_m", "passive_force_N_per_m",
        "active_normal_force_N", "passive_normal_force_N", "active_normal_pressure_Pa",
        "passive_normal_pressure_Pa"})
    EXPECT_TRUE(summary.contains(key)) << key;
}

TEST(Cli, SetOverridesWithTheSameValidation)
{
  const auto heavier = run_beltsim("theory --json --set \"material/bulk density=3180\" --output " +
                                   fresh_directory("heavier"));
  const auto normal = run_beltsim("theory --json --output " + fresh_directory("normal"));
  ASSERT_EQ(heavier.exit_code, 0) << heavier.err;
  // Thrust is proportional to the unit weight.
  EXPECT_NEAR(heavier.summary()["active_force_N_per_m"].get<double>(),
              2.0 * normal.summary()["active_force_N_per_m"].get<double>(), 1e-9 * 200);

  const auto bad = run_beltsim("theory --set \"material/bulk density=-1\"");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("material/bulk density"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("-1"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("1...25000"), std::string::npos) << bad.err;

  const auto unknown = run_beltsim("theory --set \"material/bulk densty=1\"");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("bulk densty"), std::string::npos) << unknown.err;
}

TEST(Cli, BadValueInFileNamesFileLineAndParameter)
{
  const auto dir = fresh_directory("badfile");
  {
    std::ofstream prm(dir + "/bad.prm");
    prm << "subsection trough\n  set wing angle = 35\nend\nsubsection material\n"
           "  set wall friction angle = 95\nend\n";
  }
  const auto run = run_beltsim("theory " + dir + "/bad.prm --output " + dir + "/out");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("bad.prm:5"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("material/wall friction angle"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("0...89"), std::string::npos) << run.err;
  // Bad input writes nothing.
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
}

// Issue 12: one `trough` subsection.  An old name fails with one message that names its new one.
TEST(Cli, RenamedParameterInFileNamesFileLineAndNewName)
{
  const auto dir = fresh_directory("renamed_file");
  {
    std::ofstream prm(dir + "/old.prm");
    prm << "subsection belt\n  set tension = 10000\n  set trough angle = 35\nend\n";
  }
  const auto run = run_beltsim("belt " + dir + "/old.prm --output " + dir + "/out");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("old.prm:3"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("'belt/trough angle' was renamed 'trough/wing angle'"), std::string::npos)
      << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
}

TEST(Cli, RenamedParameterInSetNamesTheArgumentAndNewName)
{
  const auto renamed = run_beltsim("rig --set \"rig/side length=0.2\" --check");
  EXPECT_EQ(renamed.exit_code, 2);
  EXPECT_NE(renamed.err.find("--set \"rig/side length=0.2\""), std::string::npos) << renamed.err;
  EXPECT_NE(renamed.err.find("'rig/side length' was renamed 'trough/wing length'"),
            std::string::npos)
      << renamed.err;

  const auto removed = run_beltsim("theory --set \"trough/half width=0.3\" --check");
  EXPECT_EQ(removed.exit_code, 2);
  EXPECT_NE(removed.err.find("'trough/half width' was removed"), std::string::npos) << removed.err;
  EXPECT_NE(removed.err.find("trough/wing length"), std::string::npos) << removed.err;
}

TEST(Cli, GeometryWithoutWedgeIsBadInputNotNaN)
{
  const auto passive = run_beltsim(
      "theory --set \"trough/wing angle=60\" --set \"material/internal friction angle=60\" "
      "--set \"material/wall friction angle=40\" --set \"trough/surcharge angle=30\"");
  EXPECT_EQ(passive.exit_code, 2);
  EXPECT_NE(passive.err.find("no passive wedge"), std::string::npos) << passive.err;

  const auto narrow = run_beltsim("theory " + cases +
                                  "theory_magnetite.prm --set "
                                  "\"trough/centre width=0.02\"");
  EXPECT_EQ(narrow.exit_code, 2);
  EXPECT_NE(narrow.err.find("half width"), std::string::npos) << narrow.err;
  EXPECT_EQ(narrow.out.find("nan"), std::string::npos);
}

TEST(Cli, WrittenParameterFileReproducesTheRun)
{
  const auto first_dir = fresh_directory("first");
  const auto first =
      run_beltsim("theory " + cases + "theory_gravel.prm --json --output " + first_dir);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const auto again = run_beltsim("theory " + first_dir + "/parameters.prm --json --output " +
                                 fresh_directory("again"));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(first.summary()["passive_force_N_per_m"], again.summary()["passive_force_N_per_m"]);
}

TEST(Cli, HelpListsParametersWithUnitsAndDefaults)
{
  for (const char* args : {"--help", "theory --help"}) {
    const auto help = run_beltsim(args);
    EXPECT_EQ(help.exit_code, 0);
    EXPECT_NE(help.out.find("material/bulk density = 1590"), std::string::npos) << args;
    EXPECT_NE(help.out.find("[kg/m^3]"), std::string::npos) << args;
    EXPECT_NE(help.out.find("trough/wing angle = 35"), std::string::npos) << args;
  }
  EXPECT_EQ(run_beltsim("nosuchcommand").exit_code, 2);
  EXPECT_EQ(run_beltsim("theory --bogus").exit_code, 2);
}

TEST(Cli, BareCaseNameSelectsABuiltInCase)
{
  const auto run = run_beltsim("bench box --set \"settle steps=5\" --set \"timed steps=5\" --set "
                               "threads=1 --json --output " +
                               fresh_directory("bench_box"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto summary = run.summary();
  EXPECT_EQ(summary["particles"].get<int>(), 17820);
  EXPECT_EQ(summary["threads"].get<int>(), 1);
  // The summary's rate is the timed block's (the bench physics: tests/dem/bench).
  EXPECT_DOUBLE_EQ(summary["particle_steps_per_s"].get<double>(),
                   17820.0 * 5 / summary["timed_seconds"].get<double>());
  EXPECT_EQ(summary["timed_steps"].get<int>(), 5);
  EXPECT_EQ(run_beltsim("bench nonsense").exit_code, 2);
}

// Every case file shipped under cases/ (not the included material files) passes the full input
// validation of its command, which the file name's prefix names; --check writes nothing.
TEST(Cli, EveryShippedCaseIsValid)
{
  const std::map<std::string, std::string> command_of = {
      {"theory_", "theory"},       {"rig_", "rig"},     {"belt_", "belt"},
      {"calibrate_", "calibrate"}, {"shear_", "shear"}, {"span_", "span"}};
  const std::string dir = fresh_directory("check_cases");
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(cases)) {
    const std::string file = entry.path().filename().string();
    if (entry.path().extension() != ".prm")
      continue;
    std::string command;
    for (const auto& [prefix, name] : command_of)
      if (file.rfind(prefix, 0) == 0)
        command = name;
    ASSERT_FALSE(command.empty()) << file << ": no command for this file name";
    const auto r =
        run_beltsim(command + " " + entry.path().string() + " --check --output " + dir + "/out");
    EXPECT_EQ(r.exit_code, 0) << file << ": " << r.err;
    EXPECT_NE(r.out.find("is valid"), std::string::npos) << file;
    ++checked;
  }
  EXPECT_GE(checked, 15);
  EXPECT_FALSE(std::filesystem::exists(dir + "/out")) << "--check wrote an output folder";
}

TEST(Cli, CheckRefusesATimeStepAboveTheStableLimit)
{
  // 1 ms is far above 20 % of the Rayleigh time of 10 mm spheres (about 0.2 ms): without the
  // check here the run would start, write its folder and fail at its first step.
  for (const auto& [command, file] :
       {std::pair{"rig", "rig_default.prm"}, std::pair{"calibrate", "calibrate_river_sand.prm"},
        std::pair{"shear", "shear_gravel.prm"}}) {
    const auto r = run_beltsim(std::string(command) + " " + cases + file +
                               " --set \"dem/time step=1e-3\" --check");
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.err;
    EXPECT_NE(r.err.find("dem/time step"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("must not exceed"), std::string::npos) << r.err;
  }
}

TEST(Cli, CheckReportsBadInputLikeARun)
{
  const auto r = run_beltsim("rig " + cases + "rig_default.prm --set \"rig/frequency=-1\" --check");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("rig/frequency"), std::string::npos) << r.err;
}
