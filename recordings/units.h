#pragma once
// Unit names in recordings → factor to SI.  Spellings are those real exports
// use (TekScan writes "mm", "millimeters", "mm2"; CSV headers "Pa", "kPa").
// Matching ignores case; "²" (UTF-8 or cp1252) and "^2" count as "2".

#include <stdexcept>
#include <string_view>

namespace beltsim::recordings {

/// An unknown unit; the message lists the known ones.
class UnknownUnit : public std::invalid_argument
{
public:
  using std::invalid_argument::invalid_argument;
};

double length_to_m(std::string_view unit);    // m, cm, mm, in, and spelled out
double area_to_m2(std::string_view unit);     // m2, cm2, mm2, in2
double pressure_to_Pa(std::string_view unit); // Pa, kPa, MPa, bar, psi
double time_to_s(std::string_view unit);      // s, ms

} // namespace beltsim::recordings
