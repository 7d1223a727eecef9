// A rig filled once and oscillated from its restart after the fill: the diagnosis's perturbed
// runs start from the base runs' packings this way (app/rig_case.h, PackingSource).
#include "rig/rig_simulation.h"

#include <cstdio>
#include <gtest/gtest.h>
#include <numbers>
#include <sstream>

namespace beltsim::rig {
namespace {

// 10 mm sand in the paper's rig, a fill that is still settling (a moving bed tests the
// continuation harder) and one 20 Hz cycle: 5,500 steps of about 2,000 particles.
class ShortRig
{
public:
  explicit ShortRig(double belt_friction)
      : sizes_(dem::make_size_distribution(diameter())),
        sim_(settings(), numerics(), materials(belt_friction), *sizes_, motion(), nullptr)
  {
  }
  RigSimulation& sim() { return sim_; }
  // Every pad's samples after one cycle.
  std::vector<std::vector<double>> oscillate()
  {
    EXPECT_TRUE(sim_.oscillate());
    std::vector<std::vector<double>> out;
    for (std::size_t k = 0; k < sim_.pads().size(); ++k)
      out.push_back(sim_.pad_series(k).value);
    return out;
  }

private:
  static RigSettings settings()
  {
    RigSettings s;
    s.geometry.trough.surcharge_angle = 15.0 * std::numbers::pi / 180.0;
    s.fill.settle_time = 0.04;
    s.fill.resettle_time = 0.02;
    s.measurement.cycles = 1;
    s.measurement.discarded_cycles = 0;
    return s;
  }
  static dem::SizeDistributionSettings diameter()
  {
    dem::SizeDistributionSettings d;
    d.diameter = 0.01;
    return d;
  }
  static dem::DemSettings numerics()
  {
    dem::DemSettings d;
    d.time_step = 2e-5;
    return d;
  }
  static dem::MaterialTable materials(double belt_friction)
  {
    dem::PairProperties particles, belt, end_wall;
    belt.friction = belt_friction;
    return rig_material_table({"sand", 5e7, 0.3, 2590.0}, particles, belt, end_wall);
  }
  static std::unique_ptr<SideAngle> motion()
  {
    DriveSettings d;
    d.mean_angle = 35.0 * std::numbers::pi / 180.0;
    d.frequency = 20.0;
    return std::make_unique<DriveSideAngle>(d);
  }

  std::unique_ptr<dem::SizeDistribution> sizes_;
  RigSimulation sim_;
};

// The pads after one cycle of a rig that filled (belt friction 0.5) and of a rig of belt friction
// `reader_friction` that read its restart after the fill.
struct OnePacking
{
  std::vector<std::vector<double>> writer, reader;
  std::vector<std::string> pads;
};

OnePacking oscillate_one_packing(double reader_friction)
{
  ShortRig writer(0.5), reader(reader_friction);
  EXPECT_TRUE(writer.sim().fill());
  std::ostringstream out(std::ios::binary);
  writer.sim().write_restart(out);
  std::istringstream in(std::move(out).str(), std::ios::binary);
  reader.sim().read_restart(in);
  EXPECT_EQ(reader.sim().fill_report().particles, writer.sim().fill_report().particles);
  OnePacking r{writer.oscillate(), reader.oscillate(), {}};
  EXPECT_DOUBLE_EQ(reader.sim().oscillation_start(), writer.sim().oscillation_start());
  for (const RigPad& p : writer.sim().pads())
    r.pads.push_back(p.name);
  return r;
}

TEST(RigPacking, AFilledRigsRestartOscillatesBitIdenticallyToTheRigThatWroteIt)
{
  const OnePacking r = oscillate_one_packing(0.5);
  ASSERT_EQ(r.writer.size(), 4u);
  for (std::size_t k = 0; k < r.writer.size(); ++k) {
    EXPECT_EQ(r.writer[k].size(), 50u);               // 1 ms samples of one 50 ms cycle
    EXPECT_EQ(r.writer[k], r.reader[k]) << r.pads[k]; // to the last bit
  }
}

TEST(RigPacking, ARigOfAnotherMaterialOscillatesTheSamePackingWithItsOwnContacts)
{
  const OnePacking r = oscillate_one_packing(0.0);
  // The same bed from the same state: the first sample (1 ms, 50 steps) differs only by what
  // the belt's friction changes in 50 steps, a small part of the pad's load (4 % measured; a
  // packing filled again differs by 7-12 % per pad in its cycle means, docs/diagnosis.md); later
  // samples diverge as
  // the contacts slide differently.
  double first = 0.0, first_change = 0.0, change = 0.0;
  for (std::size_t k = 0; k < r.writer.size(); ++k) {
    first += std::abs(r.writer[k].front());
    first_change += std::abs(r.reader[k].front() - r.writer[k].front());
    for (std::size_t i = 0; i < r.writer[k].size(); ++i)
      change += std::abs(r.reader[k][i] - r.writer[k][i]);
  }
  std::printf("first sample: %.1f Pa summed over the pads, changed by %.1f Pa\n", first,
              first_change);
  EXPECT_GT(first, 0.0);
  EXPECT_LT(first_change, 0.1 * first);
  EXPECT_GT(change, 0.0); // the material did change
}

TEST(RigPacking, ARestartWrittenDuringTheFillIsRefused)
{
  ShortRig rig(0.5);
  std::ostringstream out(std::ios::binary);
  rig.sim().write_restart(out);
  ShortRig again(0.5);
  std::istringstream in(std::move(out).str(), std::ios::binary);
  EXPECT_THROW(again.sim().read_restart(in), std::runtime_error);
}

} // namespace
} // namespace beltsim::rig
