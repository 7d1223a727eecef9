#include "theory/wedge_pad_pressures.h"

namespace beltsim::theory {

WedgePadPressures wedge_pad_pressures(const trough::TroughSection& geometry,
                                      const WedgeMaterial& material, double pad_length,
                                      double gravity)
{
  const KrauseHettlerWedge wedge(geometry, material, gravity);
  const auto pressure = [&](EarthPressureState state) {
    return pad_normal_load(wedge.solve_closed_form(state).thrust, material.wall_friction_angle,
                           pad_length, geometry.loaded_wing_length)
        .normal_pressure;
  };
  return {pressure(EarthPressureState::active), pressure(EarthPressureState::passive)};
}

} // namespace beltsim::theory
