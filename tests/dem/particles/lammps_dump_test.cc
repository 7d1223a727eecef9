#include "dem/particles/lammps_dump.h"

#include <gtest/gtest.h>
#include <sstream>

namespace beltsim::dem {
namespace {

// A snapshot of two atoms as LIGGGHTS 3.8's `write_dump all custom ...` writes it, with the given
// ATOMS columns.
std::string snapshot(long step, const std::string& columns, const std::string& atoms)
{
  return "ITEM: TIMESTEP\n" + std::to_string(step) +
         "\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n-3.0000000000000000e-01 "
         "3.0000000000000000e-01\n-1.0e-03 6.6e-02\n-2.0e-02 3.0e-01\nITEM: ATOMS " +
         columns + "\n" + atoms;
}

const std::string atoms = "7 1 -0.05 0.01 0.02 0.005 0.1 0 -0.2\n"
                          "3 1 0.04 0.03 0.0051 0.005 0 0 0\n";

ParticleDump read(const std::string& text)
{
  std::istringstream in(text);
  return read_lammps_dump(in, "packing.dump");
}

// The message names the file and the line, and says what was expected.
void expect_error(const std::string& text, const std::string& where, const std::string& what)
{
  try {
    read(text);
    FAIL() << "no error for " << where;
  } catch (const DumpError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("packing.dump:" + where + ": ", 0), 0u) << m;
    EXPECT_NE(m.find(what), std::string::npos) << m;
  }
}

TEST(LammpsDump, ReadsParticlesBoxAndVelocitiesExactly)
{
  const ParticleDump d = read(snapshot(64999, "id type x y z radius vx vy vz", atoms));
  EXPECT_EQ(d.timestep, 64999);
  EXPECT_EQ(d.box_lower, Vec3(-0.3, -1e-3, -0.02));
  EXPECT_EQ(d.box_upper, Vec3(0.3, 0.066, 0.3));
  ASSERT_EQ(d.particles.size(), 2u);
  EXPECT_TRUE(d.has_velocity);
  EXPECT_EQ(d.particles[0].id, 7);
  EXPECT_EQ(d.particles[0].type, 1);
  EXPECT_EQ(d.particles[0].x, Vec3(-0.05, 0.01, 0.02));
  EXPECT_EQ(d.particles[0].radius, 0.005);
  EXPECT_EQ(d.particles[0].v, Vec3(0.1, 0.0, -0.2));
  EXPECT_EQ(d.particles[1].x.z(), 0.0051);
}

TEST(LammpsDump, FindsColumnsByNameInAnyOrderAndIgnoresOthers)
{
  const ParticleDump d =
      read(snapshot(1, "radius z mass y x type id",
                    "0.004 0.3 1e-3 0.2 0.1 2 11\n0.006 0.6 1e-3 0.5 0.4 1 12\n"));
  EXPECT_FALSE(d.has_velocity);
  EXPECT_EQ(d.particles[0].id, 11);
  EXPECT_EQ(d.particles[0].type, 2);
  EXPECT_EQ(d.particles[0].x, Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(d.particles[0].radius, 0.004);
  EXPECT_EQ(d.particles[1].v, Vec3::Zero());
}

TEST(LammpsDump, TakesTheLastSnapshot)
{
  const ParticleDump d = read(snapshot(100, "id type x y z radius vx vy vz", atoms) +
                              snapshot(200, "id type x y z radius vx vy vz", atoms));
  EXPECT_EQ(d.timestep, 200);
  EXPECT_EQ(d.particles.size(), 2u);
}

TEST(LammpsDump, MalformedFilesNameFileLineAndWhatWasExpected)
{
  expect_error(snapshot(1, "id type x z radius", atoms), "9", "column 'y'");
  expect_error(snapshot(1, "id type x y z radius vx vy", atoms), "9", "vx vy vz");
  expect_error(
      snapshot(1, "id type x y z radius vx vy vz",
               "7 1 -0.05 0.01 0.02 0.005 0.1 0 -0.2\n3 1 0.04 0.0x3 0.0051 0.005 0 0 0\n"),
      "11", "a number in column 'y', got '0.0x3'");
  expect_error(snapshot(1, "id type x y z radius vx vy vz", atoms.substr(0, atoms.find('\n') + 1)),
               "10", "2 atom lines, found 1");
  expect_error(snapshot(1, "id type x y z radius vx vy vz", "7 1 -0.05 0.01\n"), "10", "9 values");
  expect_error(snapshot(1, "id type x y z radius", "7 1 0 0 0 -0.005\n3 1 0 0 0 0.005\n"), "10",
               "radius > 0");
  expect_error("ITEM: TIMESTEP\n12\nITEM: NUMBER OF ATOMS\n", "3", "the number of atoms");
  expect_error("x y z\n", "1", "'ITEM: TIMESTEP'");
  try {
    read("");
    FAIL();
  } catch (const DumpError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("packing.dump: ", 0), 0u) << e.what();
  }
}

} // namespace
} // namespace beltsim::dem
