// One table of terrain models chosen by name (terrain.model in the scene).
#pragma once

#include <memory>

#include "fedem_terramechanics/core/scene_config.h"
#include "fedem_terramechanics/core/terrain.h"
#include "fedem_terramechanics/core/wheel.h"

namespace fedem_terramechanics {
namespace core {

/// Builds scene.terrain.model; an unknown name throws Error listing the valid ones.
std::unique_ptr<Terrain> makeTerrain(const SceneConfig& scene, const WheelGeometry& wheel,
                                     double vertical_mass_kg);

}  // namespace core
}  // namespace fedem_terramechanics
