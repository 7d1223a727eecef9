#pragma once

#include "dem/walls/triangle_mesh.h"

namespace beltsim::dem::test {

// A flat rectangle [x0, x1] x [y0, y1] at height z, split into nx x ny squares of two triangles
// each (normals +z).
inline TriangleMesh flat_grid(double x0, double x1, double y0, double y1, double z, int nx, int ny,
                              int material = 0)
{
  std::vector<Vec3> v;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      v.emplace_back(x0 + (x1 - x0) * i / nx, y0 + (y1 - y0) * j / ny, z);
  std::vector<std::array<int, 3>> t;
  const auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      t.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      t.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return TriangleMesh(std::move(v), std::move(t), material);
}

} // namespace beltsim::dem::test
