#pragma once

#include "dem/system/dem_system.h"

#include <iosfwd>

namespace beltsim::dem {

// Restart files: the full dynamic state of a DemSystem in a binary stream (binary_archive.h),
// so that a run read back continues bit-identically.  Stored: time and step counters, every
// owned particle field (forces included, since velocity Verlet needs them), the wall contact
// histories, the pair histories by global ids, every mesh's vertex state with its motion's
// state, and every sensor's state under its name.  Not stored: the scene itself (materials,
// walls, motions, sensors, settings), which the reader must build identically before reading.
// A sensor of the reader that the file does not name starts afresh (a continuation may add
// one); a sensor state of the file that the reader has no sensor for is skipped.
//
// Writing requests a neighbour rebuild at the next step, so the writer and a reader continue
// from identical neighbour lists.
// Serial runs only: under a decomposition of more than one rank both throw.
void write_restart(DemSystem& dem, std::ostream& out);
void read_restart(DemSystem& dem, std::istream& in);

} // namespace beltsim::dem
