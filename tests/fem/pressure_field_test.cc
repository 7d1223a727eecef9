// The tabulated pressure field of `load/pressure field file`: interpolation,
// table checks and the vertex forces it gives.
#include "fem/pressure_field.h"

#include <gtest/gtest.h>

namespace beltsim::fem {
namespace {

// p = 100 + 20 x - 30 y + 5 x y is bilinear, so interpolation reproduces it exactly.
double bilinear(double x, double y)
{
  return 100 + 20 * x - 30 * y + 5 * x * y;
}

PressureField tabulated_bilinear()
{
  PressureField f;
  f.x = {0.0, 0.5, 1.2};
  f.y = {-0.3, -0.1, 0.2, 0.3};
  for (double x : f.x)
    for (double y : f.y)
      f.pressure.push_back(bilinear(x, y));
  return f;
}

TEST(PressureField, InterpolatesABilinearFieldExactly)
{
  const PressureField f = tabulated_bilinear();
  EXPECT_NO_THROW(f.check());
  for (double x : {0.0, 0.2, 0.5, 0.77, 1.2})
    for (double y : {-0.3, -0.25, 0.0, 0.21, 0.3})
      EXPECT_NEAR(f.at(x, y), bilinear(x, y), 1e-12) << x << ", " << y;
}

TEST(PressureField, RejectsPointsOffTheGridAndMalformedTables)
{
  PressureField f = tabulated_bilinear();
  EXPECT_THROW(f.at(-0.01, 0), std::out_of_range);
  EXPECT_THROW(f.at(0.6, 0.31), std::out_of_range);
  EXPECT_NO_THROW(f.at(1.2 + 1e-12, 0.3)); // round-off at the grid's end
  f.pressure.pop_back();
  EXPECT_THROW(f.check(), std::invalid_argument);
  f = tabulated_bilinear();
  f.y[2] = f.y[1];
  EXPECT_THROW(f.check(), std::invalid_argument);
}

// Vertex forces of a uniform field are those of the same uniform pressure.
TEST(PressureField, UniformFieldGivesThePressureLoads)
{
  BeltSurface s;
  s.n_along = 2;
  s.n_across = 2;
  s.positions = {{0, -0.3, 0}, {0, 0.3, 0.1}, {1.2, -0.3, 0}, {1.2, 0.3, 0.1}};
  s.triangles = {{{0, 2, 3}}, {{0, 3, 1}}};
  PressureField f;
  f.x = {0, 1.2};
  f.y = {-0.3, 0.3};
  f.pressure = {250, 250, 250, 250};
  const BeltLoads field = pressure_field_loads(s, f);
  const BeltLoads uniform = pressure_loads(s, std::vector<double>(4, 250.0));
  ASSERT_EQ(field.forces.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_NEAR((field.forces[i] - uniform.forces[i]).norm(), 0, 1e-12);
}

} // namespace
} // namespace beltsim::fem
