#include "dem/bench/box_benchmark.h"

#include <gtest/gtest.h>

namespace beltsim::dem {

TEST(BoxBenchmark, BuildsTheLiggghtsCaseAndMeasures)
{
  // A few steps only: the full 60,000 + 20,000 run is `beltsim bench box`.
  const BoxBenchmarkResult r = run_box_benchmark({20, 10, 1});
  EXPECT_EQ(r.particles, 17820u); // as LIGGGHTS creates them
  EXPECT_EQ(r.threads, 1);
  EXPECT_GT(r.particle_steps_per_s, 0.0);
}

} // namespace beltsim::dem
