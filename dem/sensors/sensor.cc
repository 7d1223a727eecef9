#include "dem/sensors/sensor.h"

namespace beltsim::dem {

void write_series(OutputArchive& out, const TimeSeries& s)
{
  out.put_vector(s.time);
  out.put_vector(s.value);
}

void read_series(InputArchive& in, TimeSeries& s)
{
  s.time = in.get_vector<double>();
  s.value = in.get_vector<double>();
  if (s.time.size() != s.value.size())
    throw std::runtime_error("restart file: series '" + s.name + "' is damaged");
}

} // namespace beltsim::dem
