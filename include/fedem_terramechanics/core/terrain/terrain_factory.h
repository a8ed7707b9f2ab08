// One table of terrain models chosen by name (terrain.model in the scene).
#pragma once

#include <memory>

#include "fedem_terramechanics/core/rig/scene_config.h"
#include "fedem_terramechanics/core/rig/wheel.h"
#include "fedem_terramechanics/core/terrain/terrain.h"

namespace fedem_terramechanics {
namespace core {

/// The mesh wheel's probe radius the terrain uses: wheel.mesh_probe_radius_m, or with 0 the one derived
/// from the mesh for the rig's load (meshProbeRadius, wheel.mesh_probe_overlap_fraction).
double resolvedProbeRadius(const SceneConfig& scene, const WheelGeometry& wheel);

/// Builds scene.terrain.model; an unknown name throws Error listing the valid ones.
std::unique_ptr<Terrain> makeTerrain(const SceneConfig& scene, const WheelGeometry& wheel,
                                     double vertical_mass_kg);

}  // namespace core
}  // namespace fedem_terramechanics
