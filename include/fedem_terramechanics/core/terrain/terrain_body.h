// A body that a terrain carries: a wheel, with what the terrain needs of the vehicle it belongs to.
#pragma once

#include <vector>

#include "fedem_terramechanics/core/rig/wheel.h"

namespace fedem_terramechanics {
namespace core {

/// The gravity a body's vertical mass weighs under, the rig's and the vehicles' [m/s^2].
constexpr double kGravity_m_s2 = 9.81;

struct TerrainBody {
  WheelGeometry wheel;
  /// The mass the body's vertical motion moves (its share of the vehicle's): the effective mass of its
  /// contacts with hard ground and the soil's damping, and what its stable time step is found for [kg].
  double vertical_mass_kg = 0.0;
  /// A mesh wheel's probe radius on hard ground (makeWheelProbes); 0: the scene's
  /// wheel.mesh_probe_radius_m (as the terrain factory resolves it) [m].
  double mesh_probe_radius_m = 0.0;
};

/// Each body's weight, its vertical mass under kGravity_m_s2: the loads a terrain's stable step is
/// found for [N].
inline std::vector<double> bodyWeights(const std::vector<TerrainBody>& bodies) {
  std::vector<double> w;
  for (const TerrainBody& b : bodies) w.push_back(b.vertical_mass_kg * kGravity_m_s2);
  return w;
}

}  // namespace core
}  // namespace fedem_terramechanics
