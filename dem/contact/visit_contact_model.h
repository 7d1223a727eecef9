#pragma once

#include "dem/contact/hertz_mindlin.h"
#include "dem/contact/linear_spring_dashpot.h"

#include <stdexcept>

namespace beltsim::dem {

// Calls f(model) with the concrete model type, so that templated force loops inline the law.
template <class F>
decltype(auto) visit_contact_model(const ContactModel& model, F&& f)
{
  switch (model.kind()) {
  case ContactModelKind::hertz_mindlin:
    return f(static_cast<const HertzMindlin&>(model));
  case ContactModelKind::linear_spring_dashpot:
    return f(static_cast<const LinearSpringDashpot&>(model));
  }
  throw std::invalid_argument("unknown contact model");
}

} // namespace beltsim::dem
