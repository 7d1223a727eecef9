#include "dem/system/coefficient_table.h"

namespace beltsim::dem {

CoefficientTable::CoefficientTable(const ContactModel& model, const MaterialTable& materials)
    : n_(materials.size()), table_(static_cast<std::size_t>(n_ * n_))
{
  for (int a = 0; a < n_; ++a)
    for (int b = 0; b < n_; ++b)
      table_[static_cast<std::size_t>(a * n_ + b)] =
          b < a ? (*this)(b, a)
                : model.coefficients(materials.material(a), materials.material(b),
                                     materials.pair(a, b));
}

} // namespace beltsim::dem
