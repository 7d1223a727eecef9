// Catmull-Rom interpolation of the periodic belt field and the belt-frame wave built on it.
#include "coupling/belt_wave_motion.h"
#include "coupling/periodic_belt_field.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace beltsim::coupling {

namespace {

constexpr double a = 1.2;
constexpr double two_pi = 2 * std::numbers::pi;

// A smooth periodic sag u_z = -A (1 - cos(2 pi x / a)) / 2 on every column.
PeriodicBeltField sag_field(std::size_t rows, std::size_t columns, double amplitude)
{
  PeriodicBeltField f(rows, columns, a);
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < columns; ++j)
      f.at(i, j) = Vec3(0, 0, -0.5 * amplitude * (1 - std::cos(two_pi * i * f.row_spacing() / a)));
  return f;
}

} // namespace

// Catmull-Rom's slope error on a wave of wavenumber k at row spacing h leads with (k h)^2 / 6 of
// the slope's amplitude (4.6e-4 at 120 rows, as measured); its value error is below 2e-6 of the
// amplitude (measured 1.1e-6).
TEST(PeriodicBeltField, InterpolatesASmoothPeriodicSagAndItsSlope)
{
  const double amplitude = 0.007;
  const PeriodicBeltField f = sag_field(120, 3, amplitude);
  const double slope_amplitude = 0.5 * amplitude * two_pi / a;
  const double kh = two_pi / a * f.row_spacing();
  for (double x = -0.3; x < 2.5; x += 0.0137) {
    const double exact = -0.5 * amplitude * (1 - std::cos(two_pi * x / a));
    const double exact_slope = -0.5 * amplitude * two_pi / a * std::sin(two_pi * x / a);
    EXPECT_NEAR(f.value(x, 1).z(), exact, 2e-6 * amplitude) << x;
    EXPECT_NEAR(f.x_derivative(x, 1).z(), exact_slope, 1.05 * kh * kh / 6 * slope_amplitude) << x;
  }
}

TEST(PeriodicBeltField, ReproducesItsGridValuesAndBlendsLinearly)
{
  const PeriodicBeltField f = sag_field(40, 2, 0.01), zero(40, 2, a);
  for (std::size_t i = 0; i < 40; ++i)
    EXPECT_NEAR(f.value(i * f.row_spacing(), 0).z(), f.at(i, 0).z(), 1e-15);
  const PeriodicBeltField half = zero.blended(f, 0.5);
  EXPECT_NEAR(half.rms(), 0.5 * f.rms(), 1e-15);
  EXPECT_NEAR(half.rms_difference(f), 0.5 * f.rms(), 1e-15);
}

namespace {

fem::BeltSurface flat_surface(std::size_t n_along, std::size_t n_across)
{
  fem::BeltSurface s;
  s.n_along = n_along;
  s.n_across = n_across;
  for (std::size_t i = 0; i < n_along; ++i)
    for (std::size_t j = 0; j < n_across; ++j)
      s.positions.emplace_back(a * i / (n_along - 1), 0.1 * j, 0.0);
  s.velocities.assign(s.positions.size(), Vec3::Zero());
  return s;
}

} // namespace

// The wall repeats the span beyond the seam: a vertex and its periodic image coincide in (y, z)
// and lie one period apart in x.
TEST(BeltWall, WrapsTheSpanAcrossThePeriodicSeam)
{
  const BeltWall wall(flat_surface(121, 4), a, 2, 3, -0.0045);
  const std::size_t rows = wall.n_vertices() / wall.columns();
  EXPECT_EQ(rows, 2 * 120 + 2 * 3 + 1);
  EXPECT_NEAR(wall.material_x(0), -3 * a / 120, 1e-12);
  EXPECT_NEAR(wall.material_x(wall.n_vertices() - 1), 2 * a + 3 * a / 120, 1e-12);
  const std::size_t image = 120 * wall.columns() + 2; // one period further
  EXPECT_NEAR(wall.reference(image).x() - wall.reference(2).x(), a, 1e-12);
  EXPECT_DOUBLE_EQ(wall.reference(image).y(), wall.reference(2).y());
  EXPECT_DOUBLE_EQ(wall.reference(2).z(), -0.0045);
}

// In the belt frame a vertex at material X sits at the lab-frame shape at X + phase(t), and
// moves with v du/dx; phase is the integral of the ramped speed.
TEST(BeltWaveMotion, CarriesTheSagThroughTheBeltAsAWave)
{
  const double amplitude = 0.006, v = 2.0, ramp = 0.2;
  const double slope_amplitude = 0.5 * amplitude * two_pi / a, kh = two_pi / 120;
  const BeltWall wall(flat_surface(121, 3), a, 1, 2, 0.0);
  BeltWaveMotion motion(wall, Frame::belt, sag_field(120, 3, amplitude));
  motion.ramp_speed(0.0, ramp, v);
  EXPECT_NEAR(motion.phase(0.1), 0.5 * v / ramp * 0.01, 1e-12);
  EXPECT_NEAR(motion.phase(0.5), 0.5 * v * ramp + v * 0.3, 1e-12);
  dem::TriangleMesh mesh = wall.mesh(1);
  dem::WallContactList none;
  const double t = 0.5;
  motion.place({t, 1e-5, 0, none}, mesh);
  for (std::size_t k = 0; k < mesh.n_vertices(); k += 7) {
    const double x = wall.material_x(k) + motion.phase(t);
    EXPECT_NEAR(mesh.vertex(k).z(), -0.5 * amplitude * (1 - std::cos(two_pi * x / a)),
                2e-6 * amplitude);
    EXPECT_NEAR(mesh.vertex_velocity(k).z(), -v * slope_amplitude * std::sin(two_pi * x / a),
                1.05 * kh * kh / 6 * v * slope_amplitude);
  }
}

// A blend moves the shape with zero rate at both ends, and its vertex velocity integrates to
// the change of position.
TEST(BeltWaveMotion, BlendsAShapeInSmoothly)
{
  const BeltWall wall(flat_surface(41, 2), a, 1, 2, 0.0);
  BeltWaveMotion motion(wall, Frame::lab, PeriodicBeltField(40, 2, a));
  const double ramp = 0.05, dt = 1e-4;
  motion.blend_to(0.0, ramp, sag_field(40, 2, 0.01));
  dem::TriangleMesh mesh = wall.mesh(1);
  dem::WallContactList none;
  const std::size_t k = (20 + 2) * wall.columns() + 1; // mid-span, past the 2 overhang rows
  double integrated = 0.0, start = 0.0;
  for (int n = 0; n <= 500; ++n) {
    motion.place({n * dt, dt, 0, none}, mesh);
    if (n == 0) {
      start = mesh.vertex(k).z();
      EXPECT_DOUBLE_EQ(mesh.vertex_velocity(k).z(), 0.0);
    } else {
      integrated += mesh.vertex_velocity(k).z() * dt;
    }
  }
  EXPECT_NEAR(mesh.vertex(k).z(), -0.01, 1e-12);
  EXPECT_NEAR(start + integrated, -0.01, 1e-7);
  EXPECT_DOUBLE_EQ(mesh.vertex_velocity(k).z(), 0.0);
}

} // namespace beltsim::coupling
