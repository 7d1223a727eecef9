#pragma once
// The Krause-Hettler comparison of the paper's rig: the normal pressure the active and the
// passive wedge put on a pressure pad (Table 3's definition, pad_normal_load), for the rig's
// measurements to be compared with (docs/rig.md).

#include "theory/krause_hettler_wedge.h"

namespace beltsim::theory {

struct WedgePadPressures
{
  double active;  ///< [Pa] of the active wedge (thrust maximised over the slip angle)
  double passive; ///< [Pa] of the passive wedge
};

/// Both critical wedges by the closed form on a wing of the trough `geometry` filled with
/// `material`, each thrust spread over a pad of `pad_length` [m] along the belt and the loaded wing
/// length. Throws NoWedgeError where a wedge does not exist.
WedgePadPressures wedge_pad_pressures(const trough::TroughSection& geometry,
                                      const WedgeMaterial& material, double pad_length,
                                      double gravity = 9.81);

} // namespace beltsim::theory
