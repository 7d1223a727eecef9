#include "recordings/units.h"

#include <gtest/gtest.h>

namespace beltsim::recordings {
namespace {

TEST(Units, ExactFactorsToSi)
{
  EXPECT_EQ(length_to_m("m"), 1.0);
  EXPECT_EQ(length_to_m("cm"), 1e-2);
  EXPECT_EQ(length_to_m("mm"), 1e-3);
  EXPECT_EQ(length_to_m("millimeters"), 1e-3);
  EXPECT_EQ(length_to_m("in"), 0.0254);
  EXPECT_EQ(area_to_m2("mm2"), 1e-6);
  EXPECT_EQ(area_to_m2("cm2"), 1e-4);
  EXPECT_EQ(pressure_to_Pa("Pa"), 1.0);
  EXPECT_EQ(pressure_to_Pa("kPa"), 1e3);
  EXPECT_EQ(pressure_to_Pa("MPa"), 1e6);
  EXPECT_EQ(pressure_to_Pa("bar"), 1e5);
  // 1 lbf/in² = 0.45359237 kg · 9.80665 m/s² / (0.0254 m)² = 6894.757293168… Pa.
  EXPECT_DOUBLE_EQ(pressure_to_Pa("psi"), 6894.757293168361);
  EXPECT_NEAR(pressure_to_Pa("psi"), 6894.757, 5e-4);
  EXPECT_EQ(time_to_s("s"), 1.0);
  EXPECT_EQ(time_to_s("ms"), 1e-3);
}

TEST(Units, SpellingsOfRealExports)
{
  EXPECT_EQ(pressure_to_Pa("KPA"), 1e3);
  EXPECT_EQ(length_to_m(" Millimeters "), 1e-3);
  EXPECT_EQ(area_to_m2("mm^2"), 1e-6);
  EXPECT_EQ(area_to_m2("mm\xc2\xb2"), 1e-6); // UTF-8 "²"
  EXPECT_EQ(area_to_m2("mm\xb2"), 1e-6);     // cp1252 "²"
}

TEST(Units, UnknownUnitsNameThemselvesAndTheKnownOnes)
{
  try {
    pressure_to_Pa("N/cm2");
    FAIL();
  } catch (const UnknownUnit& e) {
    EXPECT_STREQ(e.what(), "unknown pressure unit 'N/cm2' (expected Pa, kPa, MPa, bar or psi)");
  }
  EXPECT_THROW(length_to_m(""), UnknownUnit);
  EXPECT_THROW(area_to_m2("mm"), UnknownUnit);
  EXPECT_THROW(time_to_s("h"), UnknownUnit);
}

} // namespace
} // namespace beltsim::recordings
