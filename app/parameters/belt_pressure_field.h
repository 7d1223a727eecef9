#pragma once
// The HDF5 layout of `load/pressure field file`: the material load on the
// belt's top face as a pressure table on a plan grid (docs/fem.md).
//   /pressure_field/x         n_x          unit "m"   along the belt, idler at x = 0
//   /pressure_field/y         n_y          unit "m"   across in plan, belt centre line at y = 0
//   /pressure_field/pressure  n_x x n_y    unit "Pa"  normal pressure, > 0 pushes on the belt
// Both axes strictly increasing; the grid must cover the top face in plan.

#include "fem/pressure_field.h"

#include <filesystem>

namespace beltsim::app {

inline constexpr const char* pressure_field_parameter = "load/pressure field file";

// Throws InputError naming the parameter, the file and what is wrong.
fem::PressureField read_pressure_field(const std::filesystem::path& file);

// Throws InputError unless the grid covers x in [0, a], |y| <= half_width.
void check_pressure_field_covers(const fem::PressureField& field, double a, double half_width);

} // namespace beltsim::app
