#include "dem/materials/material_table.h"

#include <stdexcept>

namespace beltsim::dem {

int MaterialTable::add(const Material& m, const PairProperties& default_pair)
{
  const int n = size();
  // Grow the square table by one row and column.
  std::vector<PairProperties> grown(static_cast<std::size_t>((n + 1) * (n + 1)), default_pair);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      grown[static_cast<std::size_t>(a * (n + 1) + b)] = pairs_[index(a, b)];
  pairs_.swap(grown);
  capacity_ = n + 1;
  materials_.push_back(m);
  return n;
}

void MaterialTable::set_pair(int a, int b, const PairProperties& p)
{
  if (a < 0 || b < 0 || a >= size() || b >= size())
    throw std::out_of_range("MaterialTable::set_pair: unknown material");
  if (!(p.restitution > 0.0 && p.restitution <= 1.0))
    throw std::invalid_argument("restitution must lie in (0, 1]");
  pairs_[index(a, b)] = p;
  pairs_[index(b, a)] = p;
}

MaterialTable particles_and_walls(const Material& particles, const PairProperties& particle_pair,
                                  const std::vector<WallMaterial>& walls)
{
  MaterialTable table;
  table.add(particles, particle_pair);
  for (const WallMaterial& w : walls) {
    Material solid = particles;
    solid.name = w.name;
    table.set_pair(0, table.add(solid, particle_pair), w.with_particles);
  }
  return table;
}

} // namespace beltsim::dem
