// `beltsim belt` end to end: the parameter names of issue 4, the outputs, the
// flat-belt string sag through the CLI, and the HDF5 pressure-field load.
#include "output/hdf5_file.h"
#include "tests/app/run_beltsim.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <vector>

namespace beltsim::test {
namespace {

const std::string coarse = " --set 'mesh/elements along=10' --set 'mesh/elements centre=4'"
                           " --set 'mesh/elements wing=3'";

TEST(BeltCommand, WritesProfilesFieldsPlotAndSummary)
{
  const std::string dir = fresh_directory("belt_command_outputs");
  const ProcessResult r = run_beltsim("belt " BELTSIM_SOURCE_DIR "/cases/belt_default.prm" +
                                      coarse + " --output " + dir + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = r.summary();
  for (const char* key :
       {"midspan_sag_m", "max_wing_rotation_deg", "n_dofs", "factorize_s", "solve_s"})
    EXPECT_TRUE(s.contains(key)) << key;
  // Below the sag of a string under the same load and tension, q a^2 / (8 T): bending and the
  // trough only stiffen the belt (measured: 0.24 of it on this mesh).
  const double q = -s["applied_load_N"][2].get<double>() / 1.2; // over the 1.2 m idler spacing
  const double string_sag = q * 1.2 * 1.2 / (8.0 * s["effective_tension_N"].get<double>());
  EXPECT_GT(s["midspan_sag_m"].get<double>(), 0);
  EXPECT_LT(s["midspan_sag_m"].get<double>(), string_sag);
  EXPECT_GT(s["max_wing_rotation_deg"].get<double>(), 0); // the wings open under the load
  for (const char* file : {"belt.vtu", "belt.pvd", "belt_profiles.h5", "summary.json"})
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(dir) / file)) << file;
  EXPECT_TRUE(is_png(dir + "/belt_profiles.png")) << r.err; // the install step's matplotlib
}

// Flat, bending-free belt: mid-span sag q a^2 / (8 T) within 2 %, with every
// parameter set by its issue-4 name.
TEST(BeltCommand, FlatBeltSagsLikeAStringThroughTheCli)
{
  const double a = 1.0, tension = 8000, line_load = 400, density = 1000, thickness = 0.01;
  const double q = line_load + density * 9.81 * thickness * 0.6;
  const std::string sets =
      " --set 'span/idler spacing=1.0' --set 'trough/wing angle=0'"
      " --set 'trough/centre width=0.2' --set 'trough/wing length=0.2'"
      " --set 'belt/thickness=0.01' --set 'belt/density=1000'"
      " --set 'belt/longitudinal modulus=0.5e6' --set 'belt/transverse modulus=50e6'"
      " --set 'belt/shear modulus=0.2e6' --set 'belt/poisson ratio=0.05'"
      " --set 'belt/tension=8000' --set 'belt/speed=0' --set 'load/line load=400'"
      " --set 'load/wing pressure=0'";
  const ProcessResult r = run_beltsim("belt" + coarse + sets + " --output " +
                                      fresh_directory("belt_command_string") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double expected = q * a * a / (8 * tension);
  EXPECT_NEAR(r.summary()["midspan_sag_m"].get<double>(), expected, 0.02 * expected);
}

TEST(BeltCommand, SlackBeltIsAnInputError)
{
  const ProcessResult r = run_beltsim("belt --set 'belt/tension=10' --set 'belt/speed=5'" + coarse +
                                      " --output " + fresh_directory("belt_command_slack"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("belt/tension"), std::string::npos) << r.err;
}

// A pressure table in the layout of `load/pressure field file` (docs/fem.md),
// n_x x n_y points over [0, a] x [-y_edge, y_edge], all at `pressure`.
std::string write_uniform_field(const std::string& name, double a, double y_edge, double pressure,
                                const std::string& x_unit = "m")
{
  const std::string file = fresh_directory(name) + "/field.h5";
  const std::size_t n_x = 7, n_y = 5;
  std::vector<double> x, y;
  for (std::size_t i = 0; i < n_x; ++i)
    x.push_back(a * i / (n_x - 1));
  for (std::size_t j = 0; j < n_y; ++j)
    y.push_back(-y_edge + 2 * y_edge * j / (n_y - 1));
  output::Hdf5File h5(file);
  h5.write("/pressure_field/x", x, x_unit);
  h5.write("/pressure_field/y", y, "m");
  h5.write("/pressure_field/pressure", std::vector<double>(n_x * n_y, pressure), n_x, n_y, "Pa");
  h5.commit();
  return file;
}

const std::string flat_belt = coarse + " --set 'trough/wing angle=0' --set 'load/wing pressure=0'";

// On a flat belt a uniform pressure p on the top face (width B) is the line
// load q = p B: the same total load, and the sag within 1 % (the field is
// lumped onto the BeltSurface vertices, the line load integrated on the faces).
TEST(BeltCommand, UniformPressureFieldSagsLikeTheLineLoad)
{
  const double a = 1.2, width = 0.6, q = 300;
  const std::string field = write_uniform_field("belt_field_input", a, width / 2, q / width);
  const ProcessResult line = run_beltsim("belt " BELTSIM_SOURCE_DIR "/cases/belt_default.prm" +
                                         flat_belt + " --set 'load/line load=300' --output " +
                                         fresh_directory("belt_field_line") + " --json");
  const ProcessResult pressure =
      run_beltsim("belt " BELTSIM_SOURCE_DIR "/cases/belt_default.prm" + flat_belt +
                  " --set 'load/line load=0' --set 'load/pressure field file=" + field +
                  "' --output " + fresh_directory("belt_field_pressure") + " --json");
  ASSERT_EQ(line.exit_code, 0) << line.err;
  ASSERT_EQ(pressure.exit_code, 0) << pressure.err;
  const nlohmann::json l = line.summary(), p = pressure.summary();
  const double line_z = l["applied_load_N"][2].get<double>();
  EXPECT_NEAR(p["applied_load_N"][2].get<double>(), line_z, 1e-9 * std::abs(line_z));
  const double sag = l["midspan_sag_m"].get<double>();
  EXPECT_GT(sag, 0);
  EXPECT_NEAR(p["midspan_sag_m"].get<double>(), sag, 0.01 * sag);
}

TEST(BeltCommand, BadPressureFieldIsAnInputError)
{
  const auto run = [](const std::string& field, const std::string& line_load) {
    return run_beltsim("belt " BELTSIM_SOURCE_DIR "/cases/belt_default.prm" + flat_belt +
                       " --set 'load/line load=" + line_load +
                       "' --set 'load/pressure field file=" + field + "' --output " +
                       fresh_directory("belt_field_bad"));
  };
  struct Case
  {
    std::string field, line_load, message;
  };
  const std::vector<Case> cases = {
      {"no_such_file.h5", "0", "no HDF5 file"},
      {write_uniform_field("belt_field_mm", 1.2, 0.3, 500, "mm"), "0", "unit 'mm'"},
      {write_uniform_field("belt_field_short", 1.0, 0.3, 500), "0", "cover the span"},
      {write_uniform_field("belt_field_narrow", 1.2, 0.2, 500), "0", "cover the top face"},
      {write_uniform_field("belt_field_both", 1.2, 0.3, 500), "300", "set load/line load"},
  };
  for (const Case& c : cases) {
    const ProcessResult r = run(c.field, c.line_load);
    EXPECT_EQ(r.exit_code, 2) << c.message;
    EXPECT_NE(r.err.find("load/pressure field file"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  }
}

} // namespace
} // namespace beltsim::test
