#pragma once
// Subsection `synth` of `beltsim synth`: the hidden effects, how the hidden-truth run differs
// from the case (other packings, a finer time step), and the pressure-mapping sensor that
// records it (sensels, noise, gain jitter, 8-bit quantisation, noise threshold).

#include "diagnosis/mechanism.h"

#include <deal.II/base/parameter_handler.h>
#include <optional>
#include <string>
#include <vector>

namespace beltsim::app {

struct SynthParameters
{
  /// An effect hidden in the truth, and its parameter's value there (none: concealed).
  struct Effect
  {
    diagnosis::MechanismKind kind;
    std::optional<double> size;
  };
  std::vector<Effect> effects;   ///< in the order of the rig; none: the null control
  double concealed_rise = 0.125; ///< of the global RMSE, for each effect sized auto
  unsigned noise_seed = 1;
  unsigned seed_offset = 1000; ///< truth packings: dem/seed + this
  double time_step_factor = 0.8;
  int rows = 8, cols = 8;
  double frame_interval = 0.004; ///< [s]
  double white_noise = 150.0;    ///< per sensel and frame [Pa]
  double ar_noise = 100.0;       ///< stationary sd of the AR(1) sensel noise [Pa]
  double ar_coefficient = 0.8;   ///< per frame
  double gain_jitter = 0.01;     ///< sd of the gain from cycle to cycle
  double full_scale = 0.0;       ///< saturation pressure [Pa]; 0: twice the highest sample
  int noise_threshold = 2;       ///< counts
  std::vector<std::string> pads;

  static void declare(dealii::ParameterHandler& prm);
  /// Throws InputError naming the parameter, the value and what is allowed.
  void parse(dealii::ParameterHandler& prm, double pad_sample_interval);
};

} // namespace beltsim::app
