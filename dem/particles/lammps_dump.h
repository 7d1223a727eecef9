#pragma once
// Reading particles from a LIGGGHTS/LAMMPS text dump (`dump custom` or `write_dump ... custom`):
// users come from LIGGGHTS, and a packing made there can be started in beltsim.

#include "dem/core/vec3.h"

#include <cstddef>
#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

namespace beltsim::dem {

class DumpError : public std::runtime_error
{
public:
  /// what() is "file:line: expected ..." (line 0: the file as a whole).
  DumpError(const std::string& file, std::size_t line, const std::string& expected);
  std::size_t line() const { return line_; }

private:
  std::size_t line_;
};

struct DumpParticle
{
  long id = 0;
  int type = 0;
  Vec3 x = Vec3::Zero();
  double radius = 0.0;
  Vec3 v = Vec3::Zero(); // zero if the dump has no vx vy vz
};

struct ParticleDump
{
  long timestep = 0;
  Vec3 box_lower = Vec3::Zero(), box_upper = Vec3::Zero();
  bool has_velocity = false;
  std::vector<DumpParticle> particles;
};

// The last snapshot of a text dump.  The per-atom columns are found by name in the
// `ITEM: ATOMS` header, in any order: id, type, x, y, z and radius are required, vx, vy, vz
// optional (all three or none), others ignored.  Values are taken as they are: LIGGGHTS's
// `units si` gives metres and m/s.  `name` is used in error messages.
ParticleDump read_lammps_dump(std::istream& in, const std::string& name);
ParticleDump read_lammps_dump(const std::string& path);

} // namespace beltsim::dem
