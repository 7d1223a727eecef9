#include "recordings/rig_h5_recording.h"

#include "output/hdf5_reader.h"
#include "recordings/pad_names.h"
#include "recordings/recording_error.h"
#include "recordings/units.h"

#include <cmath>
#include <optional>

namespace beltsim::recordings {

std::vector<PadRecording> read_rig_h5(const std::filesystem::path& file)
{
  const std::string source = file.string();
  const auto fail = [&](const std::string& expected) { throw RecordingError(source, 0, expected); };
  std::optional<output::Hdf5Reader> h5;
  try {
    h5.emplace(file);
  } catch (const std::runtime_error&) {
    fail("expected an HDF5 file");
  }
  // A 1-D series in SI, checked for its unit and finite values.
  const auto series = [&](const std::string& path, double (*to_si)(std::string_view)) {
    output::Hdf5Reader::Dataset d;
    try {
      d = h5->read(path);
    } catch (const std::runtime_error&) {
      fail("expected a numeric dataset " + path);
    }
    if (d.shape.size() != 1 || d.values.empty())
      fail("expected a non-empty 1-D dataset " + path);
    double factor = 1.0;
    try {
      factor = to_si(d.unit);
    } catch (const UnknownUnit& e) {
      fail("expected a known 'unit' attribute on " + path + ": " + e.what());
    }
    for (double& v : d.values) {
      if (!std::isfinite(v))
        fail("expected finite values in " + path);
      v *= factor;
    }
    return d.values;
  };

  std::vector<PadRecording> pads;
  for (const std::string_view name : rig_pad_names) {
    const std::string group = "/pads/" + pad_file_key(name);
    if (!h5->contains(group))
      continue;
    PadRecording r;
    r.pad = std::string(name);
    r.source = source;
    r.time = series(group + "/time", time_to_s);
    r.pressure = series(group + "/pressure", pressure_to_Pa);
    if (r.time.size() != r.pressure.size())
      fail("expected as many values in " + group + "/pressure as in " + group + "/time");
    for (std::size_t i = 1; i < r.time.size(); ++i)
      if (!(r.time[i] > r.time[i - 1]))
        fail("expected strictly increasing times in " + group + "/time");
    pads.push_back(std::move(r));
  }
  if (pads.empty())
    fail("expected at least one pad group /pads/<pad> (e.g. /pads/left_bottom)");
  return pads;
}

} // namespace beltsim::recordings
