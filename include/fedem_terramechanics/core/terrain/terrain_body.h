// A body that a terrain carries: a wheel, with what the terrain needs of the vehicle it belongs to.
#pragma once

#include "fedem_terramechanics/core/rig/wheel.h"

namespace fedem_terramechanics {
namespace core {

struct TerrainBody {
  WheelGeometry wheel;
  /// The mass the body's vertical motion moves (its share of the vehicle's): the effective mass of its
  /// contacts with hard ground and the soil's damping, and what its stable time step is found for [kg].
  double vertical_mass_kg = 0.0;
  /// A mesh wheel's probe radius on hard ground (makeWheelProbes); 0: the scene's
  /// wheel.mesh_probe_radius_m (as the terrain factory resolves it) [m].
  double mesh_probe_radius_m = 0.0;
};

}  // namespace core
}  // namespace fedem_terramechanics
