#include "app/parameters/belt_pressure_field.h"

#include "app/input_error.h"
#include "output/hdf5_reader.h"

#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

namespace beltsim::app {
namespace {

std::string where(const std::filesystem::path& file)
{
  return std::string(pressure_field_parameter) + ": " + file.string();
}

output::Hdf5Reader::Dataset read_dataset(const output::Hdf5Reader& h5,
                                         const std::filesystem::path& file, const std::string& path,
                                         std::size_t rank, const std::string& unit)
{
  output::Hdf5Reader::Dataset d;
  try {
    d = h5.read(path);
  } catch (const std::runtime_error& error) {
    throw InputError(std::string(pressure_field_parameter) + ": " + error.what());
  }
  if (d.shape.size() != rank)
    throw InputError(where(file) + ": " + path + " must have " + std::to_string(rank) +
                     " dimension(s), has " + std::to_string(d.shape.size()));
  if (d.unit != unit)
    throw InputError(where(file) + ": " + path + " has unit '" + d.unit + "', expected '" + unit +
                     "' (attribute \"unit\")");
  return d;
}

} // namespace

fem::PressureField read_pressure_field(const std::filesystem::path& file)
{
  std::unique_ptr<output::Hdf5Reader> h5;
  try {
    h5 = std::make_unique<output::Hdf5Reader>(file);
  } catch (const std::runtime_error& error) {
    throw InputError(std::string(pressure_field_parameter) + ": " + error.what());
  }
  fem::PressureField field;
  field.x = read_dataset(*h5, file, "/pressure_field/x", 1, "m").values;
  field.y = read_dataset(*h5, file, "/pressure_field/y", 1, "m").values;
  const auto pressure = read_dataset(*h5, file, "/pressure_field/pressure", 2, "Pa");
  if (pressure.shape[0] != field.x.size() || pressure.shape[1] != field.y.size())
    throw InputError(where(file) + ": /pressure_field/pressure is " +
                     std::to_string(pressure.shape[0]) + " x " + std::to_string(pressure.shape[1]) +
                     ", expected n_x x n_y = " + std::to_string(field.x.size()) + " x " +
                     std::to_string(field.y.size()));
  field.pressure = pressure.values;
  try {
    field.check();
  } catch (const std::invalid_argument& error) {
    throw InputError(where(file) + ": " + error.what());
  }
  return field;
}

void check_pressure_field_covers(const fem::PressureField& field, double a, double half_width)
{
  // The round-off slack of PressureField::at.
  const auto covers = [](const std::vector<double>& axis, double lo, double hi) {
    const double slack = 1e-9 * (axis.back() - axis.front());
    return axis.front() <= lo + slack && axis.back() >= hi - slack;
  };
  std::ostringstream out;
  if (!covers(field.x, 0, a))
    out << "x = [" << field.x.front() << ", " << field.x.back() << "] m must cover the span [0, "
        << a << "] m";
  else if (!covers(field.y, -half_width, half_width))
    out << "y = [" << field.y.front() << ", " << field.y.back()
        << "] m must cover the top face in plan, [" << -half_width << ", " << half_width << "] m";
  else
    return;
  throw InputError(std::string(pressure_field_parameter) + ": " + out.str());
}

} // namespace beltsim::app
