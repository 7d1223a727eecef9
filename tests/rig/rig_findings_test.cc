#include "rig/rig_findings.h"

#include <gtest/gtest.h>
#include <map>

namespace beltsim::rig {
namespace {

// The 10 mm river sand run of docs/validation.md: profiles in 10 mm bins, pad means, KH at the
// fill's density (512 / 2,393 Pa), ten cycles averaged at 2.5 Hz.
RigResults river_sand_10mm()
{
  RigResults r;
  ProfileResult& p = r.profile;
  for (int b = 0; b < 19; ++b)
    p.distance.push_back(0.005 + 0.01 * b); // bins past L = 0.13 m carry nothing
  p.open = {314, 352, 889, 732, 611, 677, 373, 639, 406, 402, 220, 159, 60, 0, 0, 0, 0, 0, 0};
  p.closed = {574, 1134, 2477, 3113, 2639, 2591, 1567, 3083, 1946, 1580,
              778, 446,  104,  0,    0,    0,    0,    0,    0};
  p.open_summary = analysis::summarise_profile(p.distance, p.open, 0.13);
  p.closed_summary = analysis::summarise_profile(p.distance, p.closed, 0.13);
  const std::pair<const char*, std::pair<double, double>> pads[] = {{"bottom", {665, 2309}},
                                                                    {"top", {377, 1446}}};
  for (const auto& [name, means] : pads) {
    PadResult pad;
    pad.name = name;
    pad.open_mean = means.first;
    pad.closed_mean = means.second;
    pad.dominant_frequency = 2.5;
    r.pads.push_back(pad);
  }
  r.cycles_used = 10;
  return r;
}

std::map<std::string, Finding> by_name(const std::vector<Finding>& findings)
{
  std::map<std::string, Finding> m;
  for (const Finding& f : findings)
    m.emplace(f.name, f);
  return m;
}

TEST(RigFindings, ReportsEachFindingOfTheRunWithThePapersRange)
{
  const RigResults r = river_sand_10mm();
  const auto f = by_name(paper_findings({r, {512.0, 2393.0}, 0.13, 2.5, "river sand"}));
  ASSERT_EQ(f.size(), 9u); // the magnetite-only finding is absent
  const auto expect = [&](const std::string& name, double value, double low, double high,
                          bool met) {
    ASSERT_TRUE(f.count(name)) << name;
    const Finding& x = f.at(name);
    EXPECT_NEAR(x.value, value, 1e-12 * std::abs(value) + 1e-15) << name;
    EXPECT_DOUBLE_EQ(x.low, low) << name;
    EXPECT_DOUBLE_EQ(x.high, high) << name;
    EXPECT_EQ(x.met(), met) << name;
  };
  const double open_mean = 5834.0 / 13.0, closed_mean = 22032.0 / 13.0;
  expect("open max in 0.5-1.2 kPa", 889.0, 500.0, 1200.0, true);
  expect("open mean / KH active within 35 %", open_mean / 512.0, 0.65, 1.35, true);
  expect("open peak in the lower half", 0.025, 0.0, 0.065, true);
  expect("open minimum at the free-surface edge", 0.125, 0.12, 0.13, true);
  expect("closed mean below KH passive", closed_mean / 2393.0, 0.0, 1.0, true);
  expect("closed peak at 0.04-0.06 m", 0.035, 0.04, 0.06, false); // the paper's window, not relaxed
  expect("top below bottom pad, open", 377.0 / 665.0, 0.0, 1.0, true);
  expect("top below bottom pad, closed", 1446.0 / 2309.0, 0.0, 1.0, true);
  // Half the spectral resolution of ten cycles at 2.5 Hz: 0.125 Hz either side.
  expect("pad spectra at the drive frequency", 2.5, 2.375, 2.625, true);
}

TEST(RigFindings, EachFindingFailsWhenItsQuantityLeavesTheRange)
{
  RigResults r = river_sand_10mm();
  r.profile.open[12] = 300.0;   // the free-surface bin no longer the lowest
  r.profile.closed[4] = 4000.0; // the closed peak at 0.045 m, inside the window
  r.profile.closed_summary =
      analysis::summarise_profile(r.profile.distance, r.profile.closed, 0.13);
  r.pads[1].closed_mean = 2400.0; // top above bottom
  r.pads[0].dominant_frequency = 2.65;
  const auto f = by_name(paper_findings({r, {512.0, 2393.0}, 0.13, 2.5, "magnetite"}));
  EXPECT_FALSE(f.at("open minimum at the free-surface edge").met());
  EXPECT_DOUBLE_EQ(f.at("open minimum at the free-surface edge").value, 0.115);
  EXPECT_TRUE(f.at("closed peak at 0.04-0.06 m").met());
  EXPECT_FALSE(f.at("top below bottom pad, closed").met());
  EXPECT_FALSE(f.at("pad spectra at the drive frequency").met());
  EXPECT_DOUBLE_EQ(f.at("pad spectra at the drive frequency").value, 2.65);
  // Magnetite's own finding: its closed mean / KH passive 0.75 here is not "significantly lower".
  ASSERT_TRUE(f.count("closed mean below half of KH passive"));
  EXPECT_FALSE(f.at("closed mean below half of KH passive").met());
  EXPECT_TRUE(f.at("closed mean below KH passive").met());
}

} // namespace
} // namespace beltsim::rig
