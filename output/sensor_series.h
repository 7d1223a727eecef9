#pragma once
// DEM sensor time series (dem::Sensor::series) into an HDF5 file.

#include "dem/sensors/sensor.h"
#include "output/hdf5_file.h"

#include <string>

namespace beltsim::output {

// Writes <group>/<series name>/time [s] and <group>/<series name>/value [its unit] for every
// series of the sensor.
void write_sensor_series(Hdf5File& file, const std::string& group, const dem::Sensor& sensor);

} // namespace beltsim::output
