// One table of terrain models chosen by name (terrain.model in the scene).
#pragma once

#include <memory>

#include "fedem_terramechanics/core/rig/scene_config.h"
#include "fedem_terramechanics/core/rig/wheel.h"
#include "fedem_terramechanics/core/terrain/terrain.h"
#include "fedem_terramechanics/core/terrain/terrain_body.h"

namespace fedem_terramechanics {
namespace core {

/// The mesh wheel's probe radius the terrain uses: wheel.mesh_probe_radius_m, or with 0 the one derived
/// from the mesh for the rig's load (meshProbeRadius, wheel.mesh_probe_overlap_fraction).
double resolvedProbeRadius(const SceneConfig& scene, const WheelGeometry& wheel);
/// The same for a wheel carrying `load_n` (a vehicle's wheel: its share of the weight).
double resolvedProbeRadius(const SceneConfig& scene, const WheelGeometry& wheel, double load_n);

/// The terrain's stable step under `loads_n` times integrator.max_step_fraction. Throws ConfigError
/// naming both when integrator.time_step_s exceeds it, unless integrator.allow_unstable_time_step.
double checkedStableTimeStep(const Terrain& terrain, const SceneConfig& scene,
                             const std::vector<double>& loads_n);
/// The longest coupling period a vehicle may exchange with the terrain at, its bodies carrying
/// `loads_n`: the terrain's couplingTimeStep times integrator.max_step_fraction [s].
double couplingPeriodLimit(const Terrain& terrain, const SceneConfig& scene,
                           const std::vector<double>& loads_n);

/// Builds scene.terrain.model carrying `bodies` (at least one); an unknown name throws Error listing the
/// valid ones. Each body's mesh_probe_radius_m is taken as given (0: scene.wheel.mesh_probe_radius_m).
std::unique_ptr<Terrain> makeTerrain(const SceneConfig& scene, const std::vector<TerrainBody>& bodies);
/// The one-wheel case, for the rig: its probe radius resolved from the rig's load (resolvedProbeRadius).
std::unique_ptr<Terrain> makeTerrain(const SceneConfig& scene, const WheelGeometry& wheel,
                                     double vertical_mass_kg);

}  // namespace core
}  // namespace fedem_terramechanics
