// What beltsim synth writes, read back by read_tekscan's parser.

#include "recordings/tekscan_reader.h"
#include "recordings/tekscan_writer.h"

#include <gtest/gtest.h>

namespace beltsim::recordings {
namespace {

TekscanMovie movie()
{
  TekscanMovie m;
  m.rows = 2;
  m.cols = 3;
  m.row_spacing = m.col_spacing = 0.00635;
  m.seconds_per_frame = 0.004;
  m.saturation_pressure = 5100.0; // 20 Pa per count
  m.noise_threshold = 2;
  m.frames = {{1000.0, 1010.0, 25.0, 0.0, 6000.0, 30.0},
              {500.0, 500.0, 500.0, 500.0, 500.0, 509.0}};
  return m;
}

TEST(TekscanCount, QuantisesToEightBitsWithTheNoiseThreshold)
{
  const TekscanMovie m = movie();
  EXPECT_EQ(tekscan_count(1000.0, m), 50);  // 1000 / 20
  EXPECT_EQ(tekscan_count(1010.0, m), 51);  // 50.5 rounds up
  EXPECT_EQ(tekscan_count(25.0, m), 0);     // 1.25 counts: below the threshold of 2
  EXPECT_EQ(tekscan_count(30.0, m), 2);     // 1.5 rounds to 2: at the threshold
  EXPECT_EQ(tekscan_count(6000.0, m), 255); // saturated
}

TEST(FormatTekscan, IsReadBackAsTheMeanOfTheQuantisedSensels)
{
  const TekscanMovie m = movie();
  const PadRecording r = parse_tekscan(format_tekscan(m), "synth.csv", "left bottom");
  ASSERT_EQ(r.pressure.size(), 2u);
  // Frame 1: counts 50, 51, 0, 0, 255, 2 -> 358 counts / 6 sensels x 20 Pa.
  EXPECT_NEAR(r.pressure[0], 358.0 / 6.0 * 20.0, 1e-6 * 1193.0);
  // Frame 2: 25 x 5 + 25 (509 / 20 = 25.45) counts.
  EXPECT_NEAR(r.pressure[1], 25.0 * 20.0, 1e-6 * 500.0);
  EXPECT_NEAR(r.time[1] - r.time[0], 0.004, 1e-12);
  ASSERT_TRUE(r.sensor.has_value());
  EXPECT_EQ(r.sensor->rows, 2u);
  EXPECT_NEAR(*r.sensor->saturation_pressure, 5100.0, 1e-6);
}

} // namespace
} // namespace beltsim::recordings
