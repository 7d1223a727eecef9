#pragma once

#include "dem/contact/contact_model.h"
#include "dem/materials/material_table.h"

#include <vector>

namespace beltsim::dem {

// PairCoefficients of every material pair for one contact model, computed once before a run.
class CoefficientTable
{
public:
  CoefficientTable() = default;
  CoefficientTable(const ContactModel& model, const MaterialTable& materials);
  const PairCoefficients& operator()(int a, int b) const
  {
    return table_[static_cast<std::size_t>(a * n_ + b)];
  }

private:
  int n_ = 0;
  std::vector<PairCoefficients> table_;
};

} // namespace beltsim::dem
