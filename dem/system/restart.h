#pragma once

#include "dem/system/dem_system.h"

#include <functional>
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
// Under a domain decomposition one file holds every rank's part: a header with the rank count
// and the decomposition's state (slab faces, balancer counters), then the state every rank
// holds alike (clock, meshes, sensors; rank 0's copy, checked to be the same on all), then each
// rank's owned particles, pair histories and removed count, gathered to rank 0 (MPI_Gatherv).
// Read on as many ranks as wrote it, every rank takes its own part and the faces back: the run
// continues bit-identically.  On another rank count (serial included) every rank reads all
// parts and keeps the particles in its slab, the faces split to equal counts: the same physics,
// not the same bits (docs/dem.md, "Restart").
//
// Writing requests a neighbour rebuild at the next step, so the writer and a reader continue
// from identical neighbour lists.
//
// write_restart is collective; the file is what rank 0's stream receives (the others' receive
// nothing).  read_restart is not: every rank reads the same file, and may fail alone (its own
// part damaged, the file unreadable there); on ranks read it inside agree_on_errors.
void write_restart(DemSystem& dem, std::ostream& out);
void read_restart(DemSystem& dem, std::istream& in);

// Runs `f` on every rank, and if it throws on any rank, throws on all (the failing ranks their
// own exception, the others one naming the lowest failing rank): a rank that fails alone must
// not leave the others waiting in the next collective.  Collective under a decomposition.
void agree_on_errors(const DemSystem& dem, const std::function<void()>& f);

} // namespace beltsim::dem
