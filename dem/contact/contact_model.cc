#include "dem/contact/contact_model.h"

#include "dem/contact/hertz_mindlin.h"
#include "dem/contact/linear_spring_dashpot.h"

#include <stdexcept>

namespace beltsim::dem {

std::unique_ptr<ContactModel> make_contact_model(ContactModelKind kind)
{
  switch (kind) {
  case ContactModelKind::hertz_mindlin:
    return std::make_unique<HertzMindlin>();
  case ContactModelKind::linear_spring_dashpot:
    return std::make_unique<LinearSpringDashpot>();
  default:
    throw std::invalid_argument("unknown contact model");
  }
}

} // namespace beltsim::dem
