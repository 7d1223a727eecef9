#pragma once

#include "dem/system/dem_system.h"

#include <iosfwd>

namespace beltsim::dem {

// Restart files: the full dynamic state of a DemSystem in a binary stream, so that a run read
// back continues bit-identically.  Stored: time and step counters, every owned particle field
// (forces included, since velocity Verlet needs them), the wall contact histories, the pair
// histories by global ids, and the vertex state of meshes without prescribed kinematics (those
// with kinematics are placed again from the time).  Not stored: the scene itself (materials,
// walls, settings), which the reader must build identically, and sensor accumulators.
//
// Writing requests a neighbour rebuild at the next step, so the writer and a reader continue
// from identical neighbour lists.
void write_restart(DemSystem& dem, std::ostream& out);
void read_restart(DemSystem& dem, std::istream& in);

} // namespace beltsim::dem
