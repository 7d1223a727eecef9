// `beltsim rig` input validation: bad values exit 2 before anything runs, naming the parameter.
#include "tests/app/run_beltsim.h"

#include <fstream>
#include <gtest/gtest.h>

namespace beltsim::test {
namespace {

const std::string rig_case = "rig " BELTSIM_SOURCE_DIR "/cases/rig_river_sand.prm ";

void expect_bad_input(const std::string& set, const std::string& named)
{
  const ProcessResult r = run_beltsim(rig_case + "--set \"" + set + "\"");
  EXPECT_EQ(r.exit_code, 2) << set << "\n" << r.err;
  EXPECT_NE(r.err.find(named), std::string::npos) << set << "\n" << r.err;
}

TEST(RigCommand, RejectsBadInputNamingTheParameter)
{
  expect_bad_input("measurement/discarded cycles=11", "measurement/discarded cycles");
  expect_bad_input("measurement/cycles=0", "measurement/cycles");
  expect_bad_input("rig/lever arm=0.005", "lever arm");
  expect_bad_input("rig/motion=table", "rig/angle table");
  expect_bad_input("rig/length=0.05", "pads/length");
  expect_bad_input("measurement/top pad start=0.15", "top pad start");
  expect_bad_input("dem/rolling model=sticky", "dem/rolling model");
  expect_bad_input("threads=-1", "threads");
  expect_bad_input("fill/method=sprinkle", "fill/method");
  expect_bad_input("restart/checkpoint interval=-1", "restart/checkpoint interval");
}

TEST(RigCommand, AMalformedDumpFillNamesTheFileTheLineAndWhatWasExpected)
{
  const std::string dir = fresh_directory("rig_bad_dump");
  const std::string bad = dir + "/bad.dump", missing = dir + "/missing.dump";
  std::ofstream(bad) << "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff ff\n"
                        "0 1\n0 1\n0 1\nITEM: ATOMS id type x y z radius\n1 1 0.1 0.2 x 0.005\n";
  for (const auto& [file, named] :
       {std::pair{bad, bad + ":10: expected a number in column 'z', got 'x'"},
        std::pair{missing, missing + ": cannot open the file"}}) {
    const ProcessResult r = run_beltsim(
        rig_case + "--check --set fill/method=dump --set \"fill/dump file=" + file + "\"");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("fill/dump file: " + named), std::string::npos) << r.err;
  }
}

TEST(RigCommand, HelpListsTheRigParametersWithUnits)
{
  const ProcessResult r = run_beltsim("rig --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* entry : {"rig/stroke = 0.012", "rig/frequency = 2.5", "dem/time step = 2e-5",
                            "measurement/closed phase = 0.25", "fill/overfill = 1.5"})
    EXPECT_NE(r.out.find(entry), std::string::npos) << entry;
  EXPECT_NE(r.out.find("[Hz]"), std::string::npos);
}

} // namespace
} // namespace beltsim::test
