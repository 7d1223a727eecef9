#include "app/parameters/synth_parameters.h"

#include "app/case_parameters.h"
#include "app/input_error.h"
#include "recordings/pad_names.h"

#include <sstream>

namespace beltsim::app {

void SynthParameters::declare(dealii::ParameterHandler& prm)
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  std::string names = "none";
  for (std::string_view n : diagnosis::mechanism_names)
    names += "|" + std::string(n);
  prm.enter_subsection("synth");
  prm.declare_entry("effect", "none", dealii::Patterns::Selection(names),
                    "The effect hidden in the recordings (a diagnosis mechanism), or none.");
  declare_quantity(prm, "effect size", "auto", dealii::Patterns::Anything(), "parameter's unit",
                   "The effect's parameter in the hidden truth (e.g. sensor/gain 1.05, "
                   "material/rolling friction 0.5); auto: the size that raises the global RMSE "
                   "against a run of the case by `concealed rise` (sensor and rig-drive "
                   "effects).");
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
  const std::string e = prm.get("effect");
  effect = e == "none" ? std::nullopt : std::optional(diagnosis::mechanism_kind(e));
  const std::string size = prm.get("effect size");
  effect_size.reset();
  if (size != "auto") {
    std::istringstream in(size);
    double v = 0.0;
    if (!(in >> v) || !(in >> std::ws).eof())
      throw InputError("synth/effect size: '" + size + "' is neither a number nor auto");
    effect_size = v;
  }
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
  std::stringstream list(prm.get("pads"));
  pads.clear();
  for (std::string item; std::getline(list, item, ',');) {
    try {
      pads.push_back(recordings::require_pad_name(item.substr(item.find_first_not_of(' '))));
    } catch (const std::exception& error) {
      throw InputError("synth/pads: '" + item + "': " + error.what());
    }
  }
  prm.leave_subsection();
  if (pads.empty())
    throw InputError("synth/pads: no pad given");
  if (effect && diagnosis::needs_simulation(*effect) && !effect_size)
    throw InputError("synth/effect size: auto conceals sensor and rig-drive effects only; " + e +
                     " needs its material parameter's value");
  if (frame_interval < pad_sample_interval)
    throw InputError("synth/frame interval: " + std::to_string(frame_interval) +
                     " s is shorter than the pads' sample interval " +
                     std::to_string(pad_sample_interval) + " s");
}

} // namespace beltsim::app
