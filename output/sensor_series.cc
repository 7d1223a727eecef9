#include "output/sensor_series.h"

namespace beltsim::output {

void write_sensor_series(Hdf5File& file, const std::string& group, const dem::Sensor& sensor)
{
  for (const dem::TimeSeries* s : sensor.series()) {
    const std::string path = group + "/" + s->name;
    file.write(path + "/time", s->time, "s");
    file.write(path + "/value", s->value, s->unit);
  }
}

} // namespace beltsim::output
