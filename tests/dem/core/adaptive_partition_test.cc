#include "dem/core/adaptive_partition.h"

#include <gtest/gtest.h>
#include <vector>

namespace beltsim::dem {

namespace {

// Estimated cost of item k: rising along the items, as near-wall particles cluster in cell order.
double cost(std::size_t k)
{
  return 1.0 + 0.01 * static_cast<double>(k);
}

double range_cost(const std::vector<std::size_t>& cuts, int t)
{
  double c = 0.0;
  for (std::size_t k = cuts[t]; k < cuts[t + 1]; ++k)
    c += cost(k);
  return c;
}

// Calls the partition `calls` times on threads of the given speeds (estimated cost per second),
// recording the times they would take; returns the last times.
std::vector<double> simulate(AdaptivePartition& partition, const std::vector<double>& speed,
                             int calls, std::size_t n = 2000)
{
  const int threads = static_cast<int>(speed.size());
  std::vector<double> seconds(threads);
  for (int c = 0; c < calls; ++c) {
    const std::vector<std::size_t>& cuts = partition.cut(n, threads, cost);
    for (int t = 0; t < threads; ++t) {
      seconds[t] = range_cost(cuts, t) / speed[t];
      partition.record(t, seconds[t]);
    }
  }
  return seconds;
}

} // namespace

TEST(AdaptivePartition, FirstCutGivesEqualEstimatedCostInOrder)
{
  AdaptivePartition partition;
  const std::size_t n = 3001;
  const std::vector<std::size_t> cuts = partition.cut(n, 3, cost);
  ASSERT_EQ(cuts.size(), 4u);
  EXPECT_EQ(cuts.front(), 0u);
  EXPECT_EQ(cuts.back(), n);
  double total = 0.0;
  for (std::size_t k = 0; k < n; ++k)
    total += cost(k);
  for (int t = 0; t < 3; ++t) {
    EXPECT_LE(cuts[t], cuts[t + 1]);
    // Within one item (at most 31 units) of a third.
    EXPECT_NEAR(range_cost(cuts, t), total / 3.0, 31.0) << "thread " << t;
  }
}

TEST(AdaptivePartition, SharesFollowTheMeasuredSpeedsUntilThreadsFinishTogether)
{
  // Thread 1 at half the speed of thread 0 (a shared core): it must get a third of the work.
  AdaptivePartition partition;
  const std::vector<double> first = simulate(partition, {2.0, 1.0}, 1);
  EXPECT_GT(first[1], 1.9 * first[0]) << "equal estimated costs at the start";
  const std::vector<double> last = simulate(partition, {2.0, 1.0}, 300);
  EXPECT_NEAR(partition.share(0), 2.0 / 3.0, 0.005);
  EXPECT_NEAR(last[1] / last[0], 1.0, 0.02);
}

TEST(AdaptivePartition, OneSlowCallMovesTheSharesOnlySlightly)
{
  AdaptivePartition partition;
  simulate(partition, {1.0, 1.0}, 50);
  ASSERT_NEAR(partition.share(0), 0.5, 1e-12);
  // One call in which thread 0 was interrupted for ten times its work.
  const std::vector<std::size_t>& cuts = partition.cut(2000, 2, cost);
  partition.record(0, 10.0 * range_cost(cuts, 0));
  partition.record(1, range_cost(cuts, 1));
  partition.cut(2000, 2, cost);
  EXPECT_GT(partition.share(0), 0.45);
  EXPECT_LT(partition.share(0), 0.5);
}

TEST(AdaptivePartition, ANewThreadCountStartsFromEqualShares)
{
  AdaptivePartition partition;
  simulate(partition, {3.0, 1.0}, 200);
  ASSERT_GT(partition.share(0), 0.7);
  partition.cut(2000, 3, cost);
  for (int t = 0; t < 3; ++t)
    EXPECT_DOUBLE_EQ(partition.share(t), 1.0 / 3.0);
}

} // namespace beltsim::dem
