// `diagnosis/run cache`: a second diagnosis of the same case reuses every run and gives the same
// diagnosis; another case reuses none; a damaged cache file is simulated again; an interrupted
// diagnosis continues from the runs it stored; a cache path that is a file is bad input; kept
// and poured perturbed runs are different runs.
// Serially and on 2 ranks, where each rank stores its own runs.
#include "tests/app/tiny_diagnosis.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace beltsim::test {
namespace {

namespace fs = std::filesystem;

nlohmann::json diagnose(const std::string& recordings, const std::string& cache,
                        const std::string& extra = "", const std::string& launcher = "")
{
  const ProcessResult r =
      run_beltsim("diagnose " + tiny_rig + tiny_diagnosis + recordings +
                      "--set \"diagnosis/run cache=" + cache + "\" " + extra + "--json",
                  launcher);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? r.summary() : nlohmann::json();
}

void expect_same_diagnosis(const nlohmann::json& a, const nlohmann::json& b)
{
  for (const auto& [key, value] : a.items())
    if (key != "wall_s" && key != "output_dir" && key != "simulations" && key != "reused_runs" &&
        key != "ranks")
      EXPECT_EQ(b[key], value) << key;
}

TEST(RunCache, ReusesTheRunsOfTheSameCaseAndOnlyThose)
{
  const std::string recordings = tiny_recordings("run_cache_synth");
  const std::string cache = fresh_directory("run_cache") + "/runs";
  const nlohmann::json first = diagnose(recordings, cache);
  ASSERT_FALSE(first.is_null());
  EXPECT_EQ(first["simulations"], 5);
  EXPECT_EQ(first["reused_runs"], 0);
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(cache))
    files.push_back(entry.path());
  EXPECT_EQ(files.size(), 5u);

  const nlohmann::json again = diagnose(recordings, cache);
  EXPECT_EQ(again["simulations"], 0);
  EXPECT_EQ(again["reused_runs"], 5);
  expect_same_diagnosis(first, again);

  // On 2 ranks each rank reads the runs it owns: the same diagnosis again.
  const nlohmann::json on_ranks = diagnose(recordings, cache, "", BELTSIM_MPIEXEC " -np 2");
  EXPECT_EQ(on_ranks["reused_runs"], 5);
  expect_same_diagnosis(first, on_ranks);

  // Another case (the particle friction) and another thread count share no run.
  EXPECT_EQ(
      diagnose(recordings, cache, "--set \"material/particle friction=0.45\" ")["reused_runs"], 0);
  EXPECT_EQ(diagnose(recordings, cache, "--set threads=2 ")["reused_runs"], 0);
  // Kept packings make other perturbed runs than poured ones (the default): the base runs alone
  // are shared.
  const nlohmann::json kept =
      diagnose(recordings, cache, "--set \"diagnosis/signature packing=kept\" ");
  EXPECT_EQ(kept["reused_runs"], 3);
  EXPECT_EQ(kept["simulations"], 2);

  // A damaged file is simulated again and replaced.
  for (const fs::path& f : files)
    fs::resize_file(f, fs::file_size(f) / 2);
  const nlohmann::json repaired = diagnose(recordings, cache);
  EXPECT_EQ(repaired["simulations"], 5);
  expect_same_diagnosis(first, repaired);
  EXPECT_EQ(diagnose(recordings, cache)["reused_runs"], 5);
}

// Ctrl-C once the first run is stored: the diagnosis stops (exit 130) with a summary that says
// where its runs are (its output folder's runs/ by default), and started again with that cache
// it reads what was done and gives the diagnosis of an uninterrupted run.
TEST(RunCache, AnInterruptedDiagnosisContinuesFromItsRuns)
{
  const std::string recordings = tiny_recordings("run_cache_interrupt_synth");
  const std::string dir = fresh_directory("run_cache_interrupt");
  const std::string runs = dir + "/out/runs";
  const ProcessResult stopped = run_beltsim(
      "diagnose " + tiny_rig + tiny_diagnosis + recordings + "--json --output " + dir + "/out",
      "bash " BELTSIM_SOURCE_DIR "/tests/app/interrupt_when_files.sh " + runs + " 1");
  EXPECT_EQ(stopped.exit_code, 130) << stopped.err;
  // Without a cache of its own it kept its runs in its output folder, and says so.
  const nlohmann::json summary = stopped.summary();
  EXPECT_TRUE(summary["interrupted"].get<bool>());
  EXPECT_EQ(summary["run_cache"], runs);
  EXPECT_GE(summary["runs_kept"].get<int>(), 1);
  const nlohmann::json resumed = diagnose(recordings, runs);
  EXPECT_GE(resumed["reused_runs"].get<int>(), 1);
  EXPECT_EQ(resumed["reused_runs"].get<int>() + resumed["simulations"].get<int>(), 5);
  expect_same_diagnosis(diagnose(recordings, fresh_directory("run_cache_uninterrupted")), resumed);
}

TEST(RunCache, APathThatIsAFileIsBadInput)
{
  const std::string file = fresh_directory("run_cache_file") + "/a_file";
  std::ofstream(file) << "not a folder\n";
  const ProcessResult r =
      run_beltsim("diagnose " + tiny_rig + tiny_diagnosis +
                  "--recording \"left bottom=" BELTSIM_SOURCE_DIR
                  "/tests/recordings/data/iscan-7.50-left_bottom.csv\" --set \"diagnosis/run "
                  "cache=" +
                  file + "\" --check");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("diagnosis/run cache"), std::string::npos) << r.err;
}

} // namespace
} // namespace beltsim::test
