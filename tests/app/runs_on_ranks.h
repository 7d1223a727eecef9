#pragma once
// A beltsim command line run serially and under mpiexec on 1, 2 and 3 ranks, one run after the
// other (each alone), for the tests that compare a command on ranks with its serial run
// (tests/rig/rig_ranks_test.cc, tests/coupling/span_ranks_test.cc).
//
// Other rank counts sum contact forces in another order, and the granular flow turns that
// round-off into another packing: their results differ from the serial run's as two seeds' do.
// Each compared result's tolerance is k sqrt(2) sigma, sigma the standard deviation of that
// result over the seeds 1-6 of the case run serially; sqrt(2) makes it the spread of a difference
// of two packings, k = 4 leaves room for sigma's uncertainty from six seeds (t(5, 0.995) = 4.03).

#include "tests/app/run_beltsim.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <initializer_list>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace beltsim::test {

class RunsOnRanks
{
public:
  // Runs `arguments` with --json --output test-output/<name>_np<N> (N = 0: serial); a run that
  // exits with a code not in `accepted` is reported and left out.
  RunsOnRanks(const std::string& mpiexec, const std::string& arguments, const std::string& name,
              std::initializer_list<int> accepted = {0})
  {
    for (int np = 0; np <= 3; ++np) {
      const std::string dir = fresh_directory(name + "_np" + std::to_string(np));
      const ProcessResult r = run_beltsim(arguments + " --json --output " + dir,
                                          np == 0 ? "" : mpiexec + " -np " + std::to_string(np));
      if (std::find(accepted.begin(), accepted.end(), r.exit_code) == accepted.end()) {
        std::cerr << "np " << np << ": exit " << r.exit_code << "\n" << r.err;
        continue;
      }
      summaries_[np] = r.summary();
      std::cout << "np " << np << ":\n" << r.out << std::endl; // the numbers, for the test log
    }
  }

  // The summary of the run on np ranks (0: the serial run); throws if that run failed.
  const nlohmann::json& summary(int np) const
  {
    const auto it = summaries_.find(np);
    if (it == summaries_.end())
      throw std::runtime_error("the run on " + std::to_string(np) + " ranks failed");
    return it->second;
  }

private:
  std::map<int, nlohmann::json> summaries_;
};

// `arguments` --json --output `dir` on 2 ranks, with Ctrl-C to rank 1 alone `seconds` after
// `dir`/`signal_after` appears (tests/rig/interrupt_one_rank.sh): the run must exit 130 on every
// rank with the summary written.  Returns the summary (empty if the run did not write it).
inline nlohmann::json interrupted_on_one_of_two_ranks(const std::string& mpiexec,
                                                      const std::string& arguments,
                                                      const std::string& dir,
                                                      const std::string& signal_after, int seconds)
{
  const ProcessResult r =
      run_beltsim(arguments + " --json --output " + dir,
                  "bash " BELTSIM_SOURCE_DIR "/tests/rig/interrupt_one_rank.sh " + dir + "/" +
                      signal_after + " " + std::to_string(seconds) + " " + mpiexec + " -np 2");
  EXPECT_EQ(r.exit_code, 130) << r.err;
  // A plot with nothing to draw yet is skipped, not blamed on python.
  EXPECT_EQ(r.err.find("plot failed"), std::string::npos) << r.err;
  nlohmann::json summary;
  if (std::ifstream in(dir + "/summary.json"); in)
    in >> summary;
  EXPECT_FALSE(summary.is_null()) << r.err;
  if (!summary.is_null())
    EXPECT_TRUE(summary["interrupted"].get<bool>());
  return summary;
}

// A result of the summary and its seed-to-seed standard deviation in the shortened case.
struct SeedSpread
{
  const char* pointer; // JSON pointer into the summary
  double sigma;
};

inline double at(const nlohmann::json& j, const char* pointer)
{
  return j.at(nlohmann::json::json_pointer(pointer)).get<double>();
}

// Each compared result of the run on np ranks within k sqrt(2) sigma (k = 4) of the serial one's.
inline void expect_within_seed_spread(const RunsOnRanks& runs, int np,
                                      const std::vector<SeedSpread>& compared)
{
  const double k = 4.0;
  for (const SeedSpread& c : compared) {
    const double serial = at(runs.summary(0), c.pointer);
    const double distributed = at(runs.summary(np), c.pointer);
    std::cout << "np " << np << " " << c.pointer << ": " << distributed << " against serial "
              << serial << ", difference " << distributed - serial << ", tolerance "
              << k * std::sqrt(2.0) * c.sigma << std::endl;
    EXPECT_NEAR(distributed, serial, k * std::sqrt(2.0) * c.sigma) << np << " " << c.pointer;
  }
}

} // namespace beltsim::test
