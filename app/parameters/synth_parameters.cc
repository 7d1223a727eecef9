#include "app/parameters/synth_parameters.h"

#include "app/case_parameters.h"
#include "app/input_error.h"
#include "recordings/pad_names.h"

#include <algorithm>
#include <sstream>

namespace beltsim::app {
namespace {

// The items of a comma-separated list, without the spaces about them; none for a blank one.
std::vector<std::string> comma_list(const std::string& text)
{
  std::vector<std::string> out;
  std::stringstream list(text);
  for (std::string item; std::getline(list, item, ',');) {
    const auto first = item.find_first_not_of(' ');
    if (first != std::string::npos)
      out.push_back(item.substr(first, item.find_last_not_of(' ') - first + 1));
  }
  return out;
}

} // namespace

void SynthParameters::declare(dealii::ParameterHandler& prm)
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  prm.enter_subsection("synth");
  prm.declare_entry("effect", "none", dealii::Patterns::Anything(),
                    "The effects hidden in the recordings, comma-separated diagnosis mechanisms "
                    "(a real rig has several), or none.");
  declare_quantity(prm, "effect size", "auto", dealii::Patterns::Anything(), "parameter's unit",
                   "Each effect's parameter in the hidden truth, comma-separated in the order of "
                   "synth/effect (e.g. sensor/gain 1.05, material/rolling friction 0.5); auto: "
                   "the size at which that effect alone raises the global RMSE against a run of "
                   "the case by `concealed rise` (sensor and rig-drive effects). One value for "
                   "several effects: auto for each.");
  declare_quantity(prm, "concealed rise", "0.125", Double(0.001, 1.0), "-",
                   "Rise of the global RMSE against a run of the case that `auto` conceals the "
                   "effect at.");
  declare_quantity(prm, "noise seed", "1", Integer(0), "-", "Seed of the sensor noise.");
  declare_quantity(prm, "seed offset", "1000", Integer(1), "-",
                   "The truth's packing seed is dem/seed plus this: other packings.");
  declare_quantity(prm, "time step factor", "0.8", Double(0.1, 1.0), "-",
                   "The truth runs with dem/time step times this: a finer step.");
  declare_quantity(prm, "rows", "8", Integer(1, 64), "-", "Sensel rows of a pad.");
  declare_quantity(prm, "cols", "8", Integer(1, 64), "-", "Sensel columns of a pad.");
  declare_quantity(prm, "frame interval", "0.004", Double(1e-4, 0.1), "s",
                   "Time between frames of the sensor.");
  declare_quantity(prm, "white noise", "150", Double(0, 1e6), "Pa",
                   "White noise of each sensel per frame.");
  declare_quantity(prm, "ar noise", "100", Double(0, 1e6), "Pa",
                   "Stationary standard deviation of each sensel's AR(1) noise.");
  declare_quantity(prm, "ar coefficient", "0.8", Double(0, 0.999), "-",
                   "Lag-one correlation of the AR(1) noise from frame to frame.");
  declare_quantity(prm, "gain jitter", "0.01", Double(0, 0.5), "-",
                   "Standard deviation of the sensor gain from cycle to cycle.");
  declare_quantity(prm, "full scale", "0", Double(0, 1e9), "Pa",
                   "Saturation pressure, count 255 of the 8-bit sensor; 0: twice the highest "
                   "pad pressure of the truth.");
  declare_quantity(prm, "noise threshold", "2", Integer(0, 255), "counts",
                   "Sensels below this many counts read zero.");
  prm.declare_entry("pads", "left bottom, left top, right bottom, right top",
                    dealii::Patterns::Anything(), "Pads to write, one TekScan file each.");
  prm.leave_subsection();
}

void SynthParameters::parse(dealii::ParameterHandler& prm, double pad_sample_interval)
{
  prm.enter_subsection("synth");
  effects.clear();
  std::string names;
  for (std::string_view n : diagnosis::mechanism_names)
    names += (names.empty() ? "" : ", ") + std::string(n);
  const std::vector<std::string> kinds = comma_list(prm.get("effect"));
  for (const std::string& k : kinds) {
    if (k == "none" && kinds.size() == 1)
      break;
    const auto known =
        std::find(diagnosis::mechanism_names.begin(), diagnosis::mechanism_names.end(), k);
    if (known == diagnosis::mechanism_names.end())
      throw InputError("synth/effect: '" + k +
                       "' is not a mechanism; allowed: none, or one or "
                       "more of " +
                       names);
    const diagnosis::MechanismKind kind = diagnosis::mechanism_kind(k);
    for (const Effect& e : effects)
      if (e.kind == kind)
        throw InputError("synth/effect: '" + k + "' is given twice");
    effects.push_back({kind, std::nullopt});
  }
  const std::vector<std::string> sizes = comma_list(prm.get("effect size"));
  if (sizes.size() != effects.size() && !(sizes.size() == 1 && sizes[0] == "auto"))
    throw InputError("synth/effect size: '" + prm.get("effect size") + "' has " +
                     std::to_string(sizes.size()) + " of the " + std::to_string(effects.size()) +
                     " values synth/effect needs; allowed: one per effect, or auto");
  for (std::size_t k = 0; k < sizes.size() && k < effects.size(); ++k) {
    if (sizes[k] == "auto")
      continue;
    std::istringstream in(sizes[k]);
    double v = 0.0;
    if (!(in >> v) || !(in >> std::ws).eof())
      throw InputError("synth/effect size: '" + sizes[k] + "' is neither a number nor auto");
    effects[k].size = v;
  }
  std::stable_sort(effects.begin(), effects.end(),
                   [](const Effect& a, const Effect& b) { return a.kind < b.kind; });
  concealed_rise = prm.get_double("concealed rise");
  noise_seed = static_cast<unsigned>(prm.get_integer("noise seed"));
  seed_offset = static_cast<unsigned>(prm.get_integer("seed offset"));
  time_step_factor = prm.get_double("time step factor");
  rows = prm.get_integer("rows");
  cols = prm.get_integer("cols");
  frame_interval = prm.get_double("frame interval");
  white_noise = prm.get_double("white noise");
  ar_noise = prm.get_double("ar noise");
  ar_coefficient = prm.get_double("ar coefficient");
  gain_jitter = prm.get_double("gain jitter");
  full_scale = prm.get_double("full scale");
  noise_threshold = prm.get_integer("noise threshold");
  pads.clear();
  for (const std::string& item : comma_list(prm.get("pads"))) {
    try {
      pads.push_back(recordings::require_pad_name(item));
    } catch (const std::exception& error) {
      throw InputError("synth/pads: '" + item + "': " + error.what());
    }
  }
  prm.leave_subsection();
  if (pads.empty())
    throw InputError("synth/pads: no pad given");
  for (const Effect& e : effects)
    if (diagnosis::needs_simulation(e.kind) && !e.size)
      throw InputError("synth/effect size: auto conceals sensor and rig-drive effects only; " +
                       std::string(diagnosis::mechanism_name(e.kind)) +
                       " needs its material parameter's value");
  if (frame_interval < pad_sample_interval)
    throw InputError("synth/frame interval: " + std::to_string(frame_interval) +
                     " s is shorter than the pads' sample interval " +
                     std::to_string(pad_sample_interval) + " s");
}

} // namespace beltsim::app
