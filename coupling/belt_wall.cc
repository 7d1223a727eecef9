#include "coupling/belt_wall.h"

#include <stdexcept>

namespace beltsim::coupling {

BeltWall::BeltWall(const fem::BeltSurface& reference, double period, int spans, int overhang_rows,
                   double datum_z)
    : columns_(reference.n_across), fe_rows_(reference.n_along - 1), period_(period), spans_(spans),
      datum_z_(datum_z)
{
  if (reference.n_along < 5 || spans < 1 || overhang_rows < 1 ||
      static_cast<std::size_t>(overhang_rows) >= fe_rows_)
    throw std::invalid_argument("BeltWall: too few surface rows for the overhang");
  const long n = static_cast<long>(fe_rows_), m = overhang_rows;
  for (long k = -m; k <= spans * n + m; ++k) {
    const long wrapped = ((k % n) + n) % n;
    const double shift = period * static_cast<double>((k - wrapped) / n);
    for (std::size_t j = 0; j < columns_; ++j) {
      Vec3 x = reference.positions[static_cast<std::size_t>(wrapped) * columns_ + j];
      reference_.push_back(x + Vec3(shift, 0.0, datum_z));
    }
  }
  const std::size_t rows = reference_.size() / columns_;
  for (std::size_t i = 0; i + 1 < rows; ++i)
    for (std::size_t j = 0; j + 1 < columns_; ++j) {
      const int v00 = static_cast<int>(i * columns_ + j), v10 = v00 + static_cast<int>(columns_);
      triangles_.push_back({v00, v10, v10 + 1});
      triangles_.push_back({v00, v10 + 1, v00 + 1});
    }
}

dem::TriangleMesh BeltWall::mesh(int material) const
{
  return dem::TriangleMesh(reference_, triangles_, material);
}

} // namespace beltsim::coupling
