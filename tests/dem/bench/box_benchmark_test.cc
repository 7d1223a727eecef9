#include "dem/bench/box_benchmark.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace beltsim::dem {

TEST(BoxBenchmark, BuildsTheLiggghtsCaseAndMeasures)
{
  // A few steps only: the full 60,000 + 20,000 run is `beltsim bench box`.
  const BoxBenchmarkResult r = run_box_benchmark({20, 10, 1, {}});
  EXPECT_EQ(r.particles, 17820u); // as LIGGGHTS creates them
  EXPECT_EQ(r.threads, 1);
  // The lowest layer starts 2.7 mm above the floor and the lattice spacing leaves 0.2 mm gaps,
  // so after 30 steps of 1e-5 s the box is in free fall: E = M (g t)^2 / 2.  Measured: 3e-13.
  const double mass = 17820 * 2590.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(0.0025, 3);
  const double v = 9.81 * 30 * 1e-5;
  EXPECT_NEAR(r.kinetic_energy, 0.5 * mass * v * v, 1e-9 * 0.5 * mass * v * v);
  // The rate is the timed block's; 1.6e7 particle-steps/s measured on one core of the shared
  // machine.  A tenth of that allows for a loaded machine; 1e9 (a particle-step per
  // nanosecond on one core) is beyond any DEM code.
  EXPECT_DOUBLE_EQ(r.particle_steps_per_s, 17820.0 * 10 / r.timed_seconds);
  EXPECT_GT(r.particle_steps_per_s, 1.6e6);
  EXPECT_LT(r.particle_steps_per_s, 1e9);
}

} // namespace beltsim::dem
