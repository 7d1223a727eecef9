#include "app/parameters/diagnosis_parameters.h"

#include "app/case_parameters.h"
#include "app/input_error.h"
#include "recordings/csv_recording_reader.h"
#include "recordings/pad_names.h"
#include "recordings/recording_error.h"
#include "recordings/rig_h5_recording.h"
#include "recordings/tekscan_reader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace beltsim::app {
namespace {

const char* default_mechanisms = "rig_compliance, sensor_gain, sensor_nonlinearity, "
                                 "sensor_hysteresis, sensor_creep, sensor_saturation, "
                                 "sensor_noise";

std::string trim(const std::string& s)
{
  const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& s, char separator)
{
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, separator);)
    if (!trim(item).empty())
      out.push_back(trim(item));
  return out;
}

// A TekScan export holds ASCII_DATA; another .csv is a table of time and pads; .h5 is rig.h5.
recordings::PadRecording read_recording(const std::string& pad, const std::filesystem::path& file)
{
  const std::string ext = file.extension().string();
  if (ext == ".h5" || ext == ".csv") {
    std::vector<recordings::PadRecording> all;
    if (ext == ".h5") {
      all = recordings::read_rig_h5(file);
    } else {
      std::ifstream in(file);
      const std::string text((std::istreambuf_iterator<char>(in)), {});
      if (text.find("ASCII_DATA") != std::string::npos)
        return recordings::read_tekscan(file, pad);
      all = recordings::read_csv_recording(file);
    }
    for (recordings::PadRecording& r : all)
      if (r.pad == pad)
        return std::move(r);
    std::string found;
    for (const recordings::PadRecording& r : all)
      found += (found.empty() ? "" : ", ") + r.pad;
    throw InputError("diagnosis/recordings: " + file.string() + " holds no pad '" + pad +
                     "' (it holds: " + found + ")");
  }
  return recordings::read_tekscan(file, pad);
}

} // namespace

void DiagnosisParameters::declare(dealii::ParameterHandler& prm)
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  prm.enter_subsection("diagnosis");
  prm.declare_entry("recordings", "", dealii::Patterns::Anything(),
                    "Pad recordings 'PAD=FILE; PAD=FILE' (TekScan .asf/.csv, CSV of time and "
                    "pads, or rig.h5); --recording \"PAD=FILE\" on the command line, repeated, "
                    "replaces the list. PAD: left bottom, "
                    "left top, right bottom, right top, bottom, top.");
  declare_quantity(prm, "seeds", "6", Integer(3, 64), "-",
                   "Simulations of the case with different packings: the simulated mean and "
                   "the packing spread of the noise model (a 10 mm rig needs 6).");
  declare_quantity(prm, "signature seeds", "3", Integer(1, 64), "-",
                   "The first seeds whose packings each DEM mechanism reruns with its parameter "
                   "changed (at most diagnosis/seeds): the difference of one bed with itself "
                   "needs fewer packings than the spread does.");
  prm.declare_entry("signature packing", "poured", dealii::Patterns::Selection("kept|poured"),
                    "Where a DEM mechanism's perturbed runs start: poured, filling again from "
                    "the same seed (the effect a recording shows: the changed material also "
                    "packs otherwise; the runs carry another packing's spread, which the CI "
                    "holds); kept, from the base runs' filled rigs (the material's effect on a "
                    "given bed, less noisy, but blind to how it packs). size_spread always "
                    "pours.");
  declare_quantity(prm, "refinements", "2", Integer(0, 5), "-",
                   "At most so many refits of a named DEM mechanism or rig_compliance to the "
                   "secant through runs at its estimate (each costs a run per signature seed); "
                   "0 also turns the contest off.");
  declare_quantity(prm, "contest share", "0.5", Double(0.0, 1.0), "-",
                   "Candidates whose score (LM) is at least this share of the best's are scored "
                   "again with runs at their one-step estimates, and those scores decide: a DEM "
                   "response need not stay linear over several steps. Each DEM contender costs a "
                   "run per signature seed, which the fit reuses if it wins; 1: only ties.");
  declare_quantity(prm, "partners", "2", Integer(0, 5), "-",
                   "At most so many further mechanisms, each found significant in what the "
                   "named one and those before it leave, fitted jointly with them (a sensor has "
                   "several effects); 0: the named one alone.");
  prm.declare_entry("mechanisms", default_mechanisms, dealii::Patterns::Anything(),
                    "Candidate mechanisms, comma-separated, from: rolling_resistance, cohesion, "
                    "end_wall_friction, belt_friction, size_spread (one perturbed run per seed "
                    "each), rig_compliance, sensor_gain, sensor_nonlinearity, sensor_hysteresis, "
                    "sensor_creep, sensor_saturation, sensor_noise.");
  declare_quantity(prm, "simulated cycles", "0", Integer(0, 100000), "-",
                   "Cycles per simulation; 0: as many as the longest recording holds (creep and "
                   "drift then share its time base).");
  declare_quantity(prm, "phase bins", "20", Integer(8, 200), "-", "Phase bins per cycle.");
  declare_quantity(prm, "discarded cycles", "1", Integer(0, 1000), "-",
                   "Start-up cycles dropped from each recording.");
  declare_quantity(prm, "frequency range", "0.02", Double(0.0005, 0.2), "-",
                   "Relative range about the drive frequency searched by the sine fit.");
  declare_quantity(prm, "significance", "0.01", Double(1e-6, 0.2), "-",
                   "Level of the global test of 'no mismatch'.");
  prm.declare_entry("run cache", "", dealii::Patterns::Anything(),
                    "Folder that keeps every simulation of the diagnosis by what defines it (the "
                    "case, the run's change, the threads, the binary), so that a diagnosis of "
                    "another recording of the same case, or an interrupted one started again, "
                    "reuses them; empty: runs/ in the output folder.");
  prm.declare_entry("held out pad", "", dealii::Patterns::Anything(),
                    "Recorded pad left out of the fit for validation; empty: the last one.");
  prm.leave_subsection();
}

void DiagnosisParameters::parse(dealii::ParameterHandler& prm, double frequency)
{
  prm.enter_subsection("diagnosis");
  seeds = prm.get_integer("seeds");
  signature_seeds = prm.get_integer("signature seeds");
  if (signature_seeds > seeds)
    throw InputError("diagnosis/signature seeds: " + std::to_string(signature_seeds) +
                     " is more than diagnosis/seeds; allowed 1 to " + std::to_string(seeds));
  poured_signatures = prm.get("signature packing") == "poured";
  settings.refinements = prm.get_integer("refinements");
  settings.contest_share = prm.get_double("contest share");
  settings.partners = prm.get_integer("partners");
  simulated_cycles = prm.get_integer("simulated cycles");
  settings.phase_bins = prm.get_integer("phase bins");
  settings.discarded_cycles = prm.get_integer("discarded cycles");
  settings.frequency_range = prm.get_double("frequency range");
  settings.alpha = prm.get_double("significance");
  const std::string held = trim(prm.get("held out pad"));
  run_cache = trim(prm.get("run cache"));
  if (!run_cache.empty() && std::filesystem::exists(run_cache) &&
      !std::filesystem::is_directory(run_cache))
    throw InputError("diagnosis/run cache: " + run_cache.string() +
                     " is a file; a folder (or a path where one can be made) is needed");
  mechanisms.clear();
  for (const std::string& name : split(prm.get("mechanisms"), ',')) {
    try {
      mechanisms.push_back(diagnosis::mechanism_kind(name));
    } catch (const std::invalid_argument& e) {
      throw InputError("diagnosis/mechanisms: " + std::string(e.what()));
    }
  }
  if (mechanisms.empty())
    throw InputError("diagnosis/mechanisms: at least one mechanism is needed");
  const std::vector<std::string> items = split(prm.get("recordings"), ';');
  prm.leave_subsection();

  if (items.empty())
    throw InputError("diagnosis/recordings: no recording given; use --recording \"PAD=FILE\"");
  recordings.clear();
  for (const std::string& item : items) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw InputError("diagnosis/recordings: '" + item + "' is not PAD=FILE");
    std::string pad;
    try {
      pad = recordings::require_pad_name(trim(item.substr(0, eq)));
    } catch (const std::invalid_argument& e) {
      throw InputError("diagnosis/recordings: '" + item + "': " + e.what());
    }
    for (const recordings::PadRecording& r : recordings)
      if (r.pad == pad)
        throw InputError("diagnosis/recordings: pad '" + pad + "' is given twice");
    const std::filesystem::path file = trim(item.substr(eq + 1));
    try {
      recordings.push_back(read_recording(pad, file));
    } catch (const recordings::RecordingError& e) {
      throw InputError(e.what());
    }
    // After the start-up: 3 training cycles, the gap, 3 held-out cycles, and the part of a
    // cycle that aligning the phase may cost.
    const recordings::PadRecording& r = recordings.back();
    const double cycles = (r.time.back() - r.time.front()) * frequency;
    const int needed = settings.discarded_cycles + 7 + settings.gap_cycles;
    if (cycles < needed) {
      std::ostringstream message;
      message.precision(3);
      message << "diagnosis/recordings: " << file.string() << " holds " << cycles << " cycles at "
              << frequency << " Hz; the diagnosis needs at least " << needed
              << " (diagnosis/discarded cycles, 3 training, a gap of " << settings.gap_cycles
              << ", 3 held out and one for the phase alignment)";
      throw InputError(message.str());
    }
  }
  settings.heldout_pad = -1;
  if (!held.empty()) {
    std::string pad;
    try {
      pad = recordings::require_pad_name(held);
    } catch (const std::invalid_argument& e) {
      throw InputError("diagnosis/held out pad: " + std::string(e.what()));
    }
    const auto it = std::find_if(recordings.begin(), recordings.end(),
                                 [&](const auto& r) { return r.pad == pad; });
    if (it == recordings.end())
      throw InputError("diagnosis/held out pad: '" + pad + "' is not among the recordings");
    settings.heldout_pad = static_cast<int>(it - recordings.begin());
  }
}

int DiagnosisParameters::cycles_to_simulate(double frequency) const
{
  if (simulated_cycles > 0)
    return simulated_cycles;
  double longest = 0.0;
  for (const recordings::PadRecording& r : recordings)
    longest = std::max(longest, (r.time.back() - r.time.front()) * frequency);
  return static_cast<int>(std::ceil(longest));
}

} // namespace beltsim::app
