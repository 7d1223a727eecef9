#include "dem/system/restart.h"
#include "restart_scene.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <sstream>

namespace beltsim::dem {

namespace {

using test::pad_of;
using test::profile_of;
using test::restart_scene;
using test::restart_scene_with_sensors;

// A scene run 12000 steps straight through, with a restart written at step 8000 (which
// rebuilds the neighbour lists), and a fresh one that reads that file and runs the rest.
template <class Scene>
std::pair<DemSystem, DemSystem> straight_and_restarted(Scene make)
{
  std::pair<DemSystem, DemSystem> runs{make(), make()};
  runs.first.run(8000);
  std::stringstream file;
  write_restart(runs.first, file);
  runs.first.run(4000);
  read_restart(runs.second, file);
  runs.second.run(4000);
  return runs;
}

} // namespace

TEST(Restart, SensorsContinueWithWhatTheyMeasuredBefore)
{
  const auto [a, b] = straight_and_restarted(restart_scene_with_sensors);

  const TimeSeries &pa = pad_of(a).pressure(), &pb = pad_of(b).pressure();
  ASSERT_EQ(pa.value.size(), 60u); // 12000 steps of 1e-5 s in samples of 2 ms
  EXPECT_GT(*std::max_element(pa.value.begin(), pa.value.end()), 0.0); // the pad is loaded
  EXPECT_EQ(pa.time, pb.time);
  EXPECT_EQ(pa.value, pb.value);
  for (std::size_t w = 0; w < 2; ++w) {
    EXPECT_EQ(profile_of(a).accumulated_time(w), profile_of(b).accumulated_time(w)) << w;
    EXPECT_EQ(profile_of(a).pressure(w), profile_of(b).pressure(w)) << w;
  }
  EXPECT_GT(profile_of(a).accumulated_time(1), 0.0);
  EXPECT_LT(profile_of(a).accumulated_time(1), 0.5 * profile_of(a).accumulated_time(0));
}

TEST(Restart, ASensorTheFileDoesNotNameStartsAfresh)
{
  DemSystem a = restart_scene();
  a.run(2000);
  std::stringstream file;
  write_restart(a, file);
  DemSystem b = restart_scene_with_sensors();
  read_restart(b, file);
  b.run(400);
  EXPECT_EQ(pad_of(b).pressure().value.size(), 2u); // only what it measured after the restart
}

TEST(Restart, ContinuesBitIdentically)
{
  const auto [a, b] = straight_and_restarted(restart_scene);

  ASSERT_GT(a.pair_contacts(), 30u); // a settled heap, not a gas
  ASSERT_EQ(a.particles().n_owned(), b.particles().n_owned());
  EXPECT_EQ(a.time(), b.time());
  for (std::size_t i = 0; i < a.particles().n_owned(); ++i) {
    ASSERT_EQ(a.particles().id[i], b.particles().id[i]);
    ASSERT_EQ(a.particles().x[i], b.particles().x[i]) << i;
    ASSERT_EQ(a.particles().omega[i], b.particles().omega[i]) << i;
  }
}

TEST(Restart, IdenticalStatesGiveIdenticalFiles)
{
  // Byte for byte, so that a restart can be checked by its hash (no padding bytes written).
  DemSystem a = restart_scene(), b = restart_scene();
  a.run(8000);
  b.run(8000);
  std::stringstream fa, fb;
  write_restart(a, fa);
  write_restart(b, fb);
  ASSERT_GT(a.pair_contacts(), 30u); // pair histories are in the file
  EXPECT_EQ(fa.str(), fb.str());
}

TEST(Restart, RejectsAForeignFile)
{
  DemSystem b = restart_scene();
  std::stringstream junk("not a restart file at all, but long enough to read a header");
  EXPECT_THROW(read_restart(b, junk), std::runtime_error);
}

} // namespace beltsim::dem
