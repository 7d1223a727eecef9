#pragma once
// Bad input: a value out of range, an unknown parameter, an inconsistent case.
// The CLI reports it in one message and exits with code 2.

#include <stdexcept>

namespace beltsim::app {

class InputError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

} // namespace beltsim::app
