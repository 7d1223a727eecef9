// `beltsim rig` restart files on MPI ranks (mpiexec -np N, oversubscribed on a 2-core machine),
// in the serial restart test's short case (short_rig.h): 2 cycles on 2 ranks straight through,
// a checkpoint after the first, against 1 cycle on 2 ranks and its restart.bin continued for
// one more, on 2 ranks, on 3 and serially.
#include "tests/app/run_beltsim.h"
#include "tests/rig/short_rig.h"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <iostream>
#include <map>
#include <sstream>
#include <vector>

namespace beltsim::test {
namespace {

const std::string mpiexec = BELTSIM_MPIEXEC " -np ";

std::string on(int np)
{
  return np == 0 ? "" : mpiexec + std::to_string(np);
}

// pads.csv's columns by name.
std::map<std::string, std::vector<double>> columns(const std::string& csv)
{
  std::istringstream in(csv);
  std::string line, name;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::istringstream head(line); std::getline(head, name, ',');)
    names.push_back(name);
  std::map<std::string, std::vector<double>> out;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    for (const std::string& n : names) {
      std::string value;
      std::getline(row, value, ',');
      out[n].push_back(std::stod(value));
    }
  }
  return out;
}

// The mean of a pad's samples in the second cycle (the one after the restart).
double second_cycle_mean(const std::map<std::string, std::vector<double>>& pads,
                         const std::string& pad)
{
  const std::vector<double>& t = pads.at("time_s");
  const std::vector<double>& p = pads.at(pad);
  const std::size_t half = t.size() / 2; // 100 samples a cycle
  double sum = 0.0;
  for (std::size_t k = half; k < t.size(); ++k)
    sum += p[k];
  return sum / static_cast<double>(t.size() - half);
}

class RigRestartOnRanks : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    straight_ = run("rig_restart_ranks_straight", 2,
                    "--set measurement/cycles=2 --set \"restart/checkpoint interval=1\"");
    first_ = run("rig_restart_ranks_first", 2, "--set measurement/cycles=1");
  }

  // `beltsim rig` of the short case in a fresh folder; its summary (null if it failed).
  static nlohmann::json run(const std::string& folder, int np, const std::string& sets)
  {
    const std::string dir = fresh_directory(folder);
    const ProcessResult r = run_beltsim(short_rig + sets + " --output " + dir, on(np));
    if (r.exit_code != 0) {
      std::cerr << folder << ": exit " << r.exit_code << "\n" << r.err;
      return nullptr;
    }
    return r.summary();
  }

  // The first half's restart.bin continued to 2 cycles on `np` ranks (0: serially).
  static nlohmann::json continued(const std::string& folder, int np)
  {
    return run(folder, np,
               "--set measurement/cycles=2 --set \"restart/file=test-output/"
               "rig_restart_ranks_first/restart.bin\"");
  }

  static inline nlohmann::json straight_, first_;
};

TEST_F(RigRestartOnRanks, TheSameRankCountContinuesBitIdentically)
{
  ASSERT_FALSE(straight_.is_null());
  ASSERT_FALSE(first_.is_null());
  const nlohmann::json second = continued("rig_restart_ranks_second", 2);
  ASSERT_FALSE(second.is_null());
  const std::string a = "test-output/rig_restart_ranks_straight/",
                    c = "test-output/rig_restart_ranks_second/";
  // Every pad sample to 17 digits, the cycle after the restart included, and the final state
  // byte for byte: every rank's particles, histories, the faces and every sensor.
  const std::string pads = read(a + "pads.csv");
  EXPECT_GT(pads.size(), 200u * 4 * 17); // 200 samples of four pads
  EXPECT_EQ(pads, read(c + "pads.csv"));
  EXPECT_EQ(read(a + "restart.bin"), read(c + "restart.bin"));
  EXPECT_EQ(second["ranks"], 2);
  EXPECT_EQ(second["cycles_run"], 2.0);
  for (const char* key : {"pads", "open_profile_Pa", "closed_profile_Pa", "particles_at_end"})
    EXPECT_EQ(second[key], straight_[key]) << key;
}

TEST_F(RigRestartOnRanks, AnotherRankCountContinuesWithTheSamePhysics)
{
  // The second cycle on 3 ranks and serially follows another trajectory (another order of the
  // force sums, then chaos).  Its pad means and the profile means must lie within k sqrt(2)
  // sigma of the straight 2-rank run's, sigma the standard deviation over the seeds 1-6 of the
  // short case run serially for 2 cycles (docs/dem.md, "Restart"), k = 4 as in rig_ranks:
  // bottom and top pads (left and right averaged) in the second cycle 36.6 Pa (mean 644 Pa)
  // and 11.9 Pa (177 Pa), the profile means over both cycles 15.1 Pa (open, 441 Pa) and
  // 40.9 Pa (closed, 332 Pa).  Before the restart every sample is the file's, to 17 digits.
  ASSERT_FALSE(straight_.is_null());
  ASSERT_FALSE(first_.is_null());
  const auto a = columns(read("test-output/rig_restart_ranks_straight/pads.csv"));
  const double k = 4.0 * std::sqrt(2.0);
  for (const int np : {3, 0}) {
    const std::string folder = "rig_restart_ranks_np" + std::to_string(np);
    const nlohmann::json s = continued(folder, np);
    ASSERT_FALSE(s.is_null()) << np;
    EXPECT_EQ(s["ranks"], np == 0 ? 1 : np);
    EXPECT_EQ(s["cycles_run"], 2.0) << np;
    EXPECT_EQ(s["particles"], straight_["particles"]) << np; // the fill's, from the file
    const auto c = columns(read("test-output/" + folder + "/pads.csv"));
    ASSERT_EQ(c.at("time_s").size(), a.at("time_s").size()) << np;
    const std::size_t half = a.at("time_s").size() / 2;
    for (const auto& [name, values] : a)
      for (std::size_t i = 0; i < half; ++i)
        ASSERT_EQ(c.at(name)[i], values[i]) << np << " " << name << " sample " << i;
    const std::vector<std::pair<const char*, double>> pads = {{"bottom_Pa", 36.6},
                                                              {"top_Pa", 11.9}};
    for (const auto& [pad, sigma] : pads) {
      const double straight = second_cycle_mean(a, pad), other = second_cycle_mean(c, pad);
      std::cout << "np " << np << " " << pad << " second cycle: " << other << " against "
                << straight << ", tolerance " << k * sigma << std::endl;
      EXPECT_NEAR(other, straight, k * sigma) << np << " " << pad;
    }
    const std::vector<std::pair<const char*, double>> profiles = {
        {"open_mean_pressure_Pa", 15.1}, {"closed_mean_pressure_Pa", 40.9}};
    for (const auto& [key, sigma] : profiles) {
      const double straight = straight_[key], other = s[key];
      std::cout << "np " << np << " " << key << ": " << other << " against " << straight
                << ", tolerance " << k * sigma << std::endl;
      EXPECT_NEAR(other, straight, k * sigma) << np << " " << key;
    }
  }
}

TEST_F(RigRestartOnRanks, AFileThatDoesNotFitIsBadInputOnEveryRank)
{
  // Not a restart file, and the restart file of a longer rig (another trough mesh): exit 2 on
  // every rank, before any step, and no rank left waiting (ctest's timeout).
  ASSERT_FALSE(first_.is_null());
  const std::string foreign = "test-output/rig_restart_ranks_first/pads.csv",
                    restart = "test-output/rig_restart_ranks_first/restart.bin";
  for (const auto& [sets, text] :
       {std::pair{"--set \"restart/file=" + foreign + "\"",
                  std::string("not a beltsim rig restart")},
        std::pair{"--set rig/length=0.08 --set \"restart/file=" + restart + "\"",
                  std::string("does not match the scene")}})
    for (const int np : {2, 3}) {
      const ProcessResult r =
          run_beltsim(short_rig + "--set measurement/cycles=2 " + sets + " --output " +
                          fresh_directory("rig_restart_ranks_bad_np" + std::to_string(np)),
                      on(np));
      EXPECT_EQ(r.exit_code, 2) << np << " " << sets << "\n" << r.err;
      EXPECT_NE(r.err.find("restart/file"), std::string::npos) << r.err;
      EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
    }
}

} // namespace
} // namespace beltsim::test
