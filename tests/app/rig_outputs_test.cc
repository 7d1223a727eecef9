// `beltsim rig` writes ParaView snapshots and the DEM time series: a short 10 mm run.
#include "output/hdf5_reader.h"
#include "tests/app/run_beltsim.h"
#include "tests/output/vtu_reader.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <numbers>
#include <regex>

using beltsim::test::fresh_directory;
using beltsim::test::run_beltsim;

TEST(RigOutputs, SnapshotsAndDemTimeSeriesOpenAndAgreeWithTheSummary)
{
  const auto dir = fresh_directory("rig_outputs");
  const auto run = run_beltsim(
      "rig " BELTSIM_SOURCE_DIR "/cases/rig_river_sand.prm --set threads=1 "
      "--set \"measurement/cycles=2\" --set \"measurement/discarded cycles=1\" "
      "--set \"fill/settle time=0.1\" --set \"fill/resettle time=0.05\" "
      "--set \"output/snapshot interval=0.1\" --set \"output/time series interval=0.01\" --json "
      "--output " +
      dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto summary = run.summary();

  // Every file the collections list exists, and the last snapshot holds the summary's fill.
  namespace fs = std::filesystem;
  const std::string pvd = beltsim::output::test::read_text(fs::path(dir) / "particles.pvd");
  const std::regex entry("file=\"([^\"]+)\"");
  std::string last;
  int listed = 0;
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), entry); it != std::sregex_iterator();
       ++it, ++listed) {
    last = (*it)[1];
    EXPECT_TRUE(fs::exists(fs::path(dir) / last)) << last;
  }
  EXPECT_GE(listed, 5); // fill (0.15 s and more) plus 0.8 s of oscillation at 0.1 s
  const std::string vtu = beltsim::output::test::read_text(fs::path(dir) / last);
  const auto radius = beltsim::output::test::data_array<double>(vtu, "radius [m]");
  EXPECT_EQ(radius.size(), summary["particles"].get<std::size_t>());
  EXPECT_TRUE(fs::exists(fs::path(dir) / "walls.pvd"));
  for (const char* png : {"pad_traces.png", "load_profiles.png"}) // the install step's matplotlib
    EXPECT_TRUE(beltsim::test::is_png(dir + "/" + png)) << png << "\n" << run.err;

  // The fill's mass is that of its spheres: 10 mm at 2590 kg/m^3 (cases/materials/river_sand*).
  const double sphere_mass = 2590.0 * std::numbers::pi / 6.0 * 1e-6;
  const double fill_mass = summary["particles"].get<double>() * sphere_mass;
  EXPECT_NEAR(summary["fill_mass_kg"].get<double>(), fill_mass, 1e-12 * fill_mass);

  // Particles that left the box after the fill are the difference between fill and end.
  const auto lost = summary["particles_lost"].get<std::size_t>();
  const auto spilled = summary["particles_spilled"].get<std::size_t>();
  ASSERT_GE(lost, spilled);
  EXPECT_EQ(summary["particles_at_end"].get<std::size_t>(),
            summary["particles"].get<std::size_t>() - (lost - spilled));
  // The rig's corners (base, side and end wall) need at most three of the four contact slots.
  EXPECT_EQ(summary["wall_contacts_dropped"].get<std::size_t>(), 0u);

  // The energies and contact counts, with units; a settled, oscillated bed has a coordination
  // number between that of a loose (about 3) and the densest packing (12).
  const beltsim::output::Hdf5Reader h5(fs::path(dir) / "rig.h5");
  const auto kinetic = h5.read("/dem/kinetic_energy/value");
  EXPECT_EQ(kinetic.unit, "J");
  EXPECT_EQ(h5.read("/dem/kinetic_energy/time").unit, "s");
  const auto z = h5.read("/dem/coordination_number/value");
  ASSERT_FALSE(z.values.empty());
  EXPECT_GT(z.values.back(), 3.0);
  EXPECT_LT(z.values.back(), 12.0);
}
