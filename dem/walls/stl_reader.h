#pragma once

#include "dem/core/vec3.h"

#include <array>
#include <string>
#include <vector>

namespace beltsim::dem {

// Reads the triangles of an ASCII or binary STL file, scaling coordinates by `scale` (e.g. 1e-3
// for millimetres).  Binary files are recognised by their size, 84 + 50 n bytes, since binary
// headers may also start with "solid".
std::vector<std::array<Vec3, 3>> read_stl(const std::string& path, double scale = 1.0);

} // namespace beltsim::dem
