#include "dem/walls/stl_reader.h"
#include "dem/walls/triangle_mesh.h"
#include "mesh_builders.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace beltsim::dem {

TEST(TriangleMesh, ClosestPointFeatures)
{
  const TriangleMesh m({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}, 0);
  auto cp = m.closest_point(0, Vec3(0.2, 0.2, 1));
  EXPECT_EQ(cp.feature, TriangleFeature::face);
  EXPECT_TRUE(cp.point.isApprox(Vec3(0.2, 0.2, 0)));
  EXPECT_NEAR(cp.bary.sum(), 1.0, 1e-15);
  cp = m.closest_point(0, Vec3(0.5, -1, 0.3));
  EXPECT_EQ(cp.feature, TriangleFeature::edge);
  EXPECT_EQ(cp.index, 0);
  EXPECT_TRUE(cp.point.isApprox(Vec3(0.5, 0, 0)));
  cp = m.closest_point(0, Vec3(2, 2, 0));
  EXPECT_EQ(cp.feature, TriangleFeature::edge);
  EXPECT_EQ(cp.index, 1);
  cp = m.closest_point(0, Vec3(-1, -1, 0));
  EXPECT_EQ(cp.feature, TriangleFeature::vertex);
  EXPECT_EQ(cp.index, 0);
}

TEST(TriangleMesh, TopologyOfAGrid)
{
  const TriangleMesh m = test::flat_grid(0, 1, 0, 1, 0, 2, 2);
  EXPECT_EQ(m.n_vertices(), 9u);
  EXPECT_EQ(m.n_triangles(), 8u);
  int boundary = 0;
  for (std::size_t t = 0; t < m.n_triangles(); ++t)
    for (int e = 0; e < 3; ++e)
      boundary += m.edge_neighbour(t, e) < 0;
  EXPECT_EQ(boundary, 8);
  EXPECT_EQ(m.vertex_neighbours(4).size(), 6u); // centre vertex of the grid
}

TEST(TriangleMesh, BarycentricWallVelocityOfADeformedMesh)
{
  TriangleMesh m({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}, 0);
  m.set_vertex_state({{0, 0, 0}, {1, 0, 0.1}, {0, 1, 0}}, {{0, 0, 1}, {0, 0, 2}, {0, 0, 4}});
  const Vec3 bary(0.5, 0.25, 0.25);
  EXPECT_NEAR(m.velocity_at(0, bary).z(), 0.5 * 1 + 0.25 * 2 + 0.25 * 4, 1e-14);
  EXPECT_NEAR(m.max_displacement(), 0.1, 1e-15);
  EXPECT_TRUE(m.reference_point(0, bary).isApprox(Vec3(0.25, 0.25, 0)));
}

TEST(TriangleMesh, SurfaceVelocityIsTangential)
{
  TriangleMesh m({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}, 0);
  m.set_surface_velocity(Vec3(2, 0, 1));
  EXPECT_TRUE(m.velocity_at(0, Vec3(1, 0, 0) / 1.0).isApprox(Vec3(2, 0, 0)));
}

TEST(StlReader, AsciiAndBinaryGiveTheSameMesh)
{
  const auto dir = std::filesystem::temp_directory_path();
  const auto ascii = dir / "beltsim_dem_test_ascii.stl", binary = dir / "beltsim_dem_test_bin.stl";
  const float tri[2][9] = {{0, 0, 0, 1000, 0, 0, 0, 1000, 0},
                           {1000, 0, 0, 1000, 1000, 0, 0, 1000, 0}};
  {
    std::ofstream f(ascii);
    f << "solid square\n";
    for (const auto& t : tri) {
      f << " facet normal 0 0 1\n  outer loop\n";
      for (int k = 0; k < 3; ++k)
        f << "   vertex " << t[3 * k] << " " << t[3 * k + 1] << " " << t[3 * k + 2] << "\n";
      f << "  endloop\n endfacet\n";
    }
    f << "endsolid square\n";
  }
  {
    std::ofstream f(binary, std::ios::binary);
    char header[80] = "solid but binary";
    f.write(header, 80);
    const std::uint32_t n = 2;
    f.write(reinterpret_cast<const char*>(&n), 4);
    for (const auto& t : tri) {
      const float normal[3] = {0, 0, 1};
      f.write(reinterpret_cast<const char*>(normal), 12);
      f.write(reinterpret_cast<const char*>(t), 36);
      const std::uint16_t attr = 0;
      f.write(reinterpret_cast<const char*>(&attr), 2);
    }
  }
  const auto a = read_stl(ascii.string(), 1e-3), b = read_stl(binary.string(), 1e-3);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  for (int t = 0; t < 2; ++t)
    for (int k = 0; k < 3; ++k)
      EXPECT_TRUE(a[t][k].isApprox(b[t][k]));
  const TriangleMesh mesh = TriangleMesh::from_soup(a, 0);
  EXPECT_EQ(mesh.n_vertices(), 4u); // shared corners merged
  EXPECT_EQ(mesh.edge_neighbour(0, 1), 1);
  EXPECT_THROW(read_stl((dir / "beltsim_no_such_file.stl").string()), std::runtime_error);
  std::filesystem::remove(ascii);
  std::filesystem::remove(binary);
}

} // namespace beltsim::dem
