#include "recordings/units.h"

#include <span>
#include <string>

namespace beltsim::recordings {

namespace {

struct Unit
{
  std::string_view name; // normalised spelling
  double factor;         // to SI
};

constexpr double inch = 0.0254;                      // m, exact by definition
constexpr double pound_force = 0.45359237 * 9.80665; // N, exact by definition

constexpr Unit lengths[] = {{"m", 1.0},           {"meter", 1.0},        {"meters", 1.0},
                            {"metre", 1.0},       {"metres", 1.0},       {"cm", 1e-2},
                            {"centimeter", 1e-2}, {"centimeters", 1e-2}, {"mm", 1e-3},
                            {"millimeter", 1e-3}, {"millimeters", 1e-3}, {"in", inch},
                            {"inch", inch},       {"inches", inch}};
constexpr Unit areas[] = {{"m2", 1.0}, {"cm2", 1e-4}, {"mm2", 1e-6}, {"in2", inch* inch}};
constexpr Unit pressures[] = {
    {"pa", 1.0}, {"kpa", 1e3}, {"mpa", 1e6}, {"bar", 1e5}, {"psi", pound_force / (inch * inch)}};
constexpr Unit times[] = {{"s", 1.0}, {"ms", 1e-3}};

/// Lower case, no surrounding blanks, and "²" or "^2" written as "2".  Bytes
/// beyond ASCII other than "²" stay as they are: the text may be cp1252.
std::string normalise(std::string_view unit)
{
  std::string out;
  for (std::size_t i = 0; i < unit.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(unit[i]);
    if (c == 0xC2 && i + 1 < unit.size() && static_cast<unsigned char>(unit[i + 1]) == 0xB2) {
      out += '2'; // UTF-8 "²"
      ++i;
    } else if (c == 0xB2) {
      out += '2'; // cp1252 "²"
    } else if (c == '^' && i + 1 < unit.size() && unit[i + 1] == '2') {
      continue; // the "2" follows
    } else if (c >= 'A' && c <= 'Z') {
      out += static_cast<char>(c - 'A' + 'a');
    } else if (c != ' ' && c != '\t') {
      out += static_cast<char>(c);
    }
  }
  return out;
}

double factor(std::span<const Unit> table, std::string_view kind, std::string_view unit,
              std::string_view known)
{
  const std::string n = normalise(unit);
  for (const Unit& u : table)
    if (u.name == n)
      return u.factor;
  throw UnknownUnit("unknown " + std::string(kind) + " unit '" + std::string(unit) +
                    "' (expected " + std::string(known) + ")");
}

} // namespace

double length_to_m(std::string_view unit)
{
  return factor(lengths, "length", unit, "m, cm, mm, millimeters or in");
}

double area_to_m2(std::string_view unit)
{
  return factor(areas, "area", unit, "m2, cm2, mm2 or in2");
}

double pressure_to_Pa(std::string_view unit)
{
  return factor(pressures, "pressure", unit, "Pa, kPa, MPa, bar or psi");
}

double time_to_s(std::string_view unit)
{
  return factor(times, "time", unit, "s or ms");
}

} // namespace beltsim::recordings
