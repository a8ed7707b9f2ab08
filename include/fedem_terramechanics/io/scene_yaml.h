// YAML -> core::SceneConfig. Absent keys keep the struct defaults; unknown keys are errors; every
// problem is reported at once in one core::ConfigError. A scene file may also hold the node's
// settings (its `node` section): they are the ROS node's, read by it (ros/node_config.h), and left
// alone here, so that the tools read the same files.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "fedem_terramechanics/core/rig/scene_config.h"
#include "fedem_terramechanics/io/schema.h"
#include "fedem_terramechanics/io/urdf_wheel.h"

namespace fedem_terramechanics {
namespace io {

/// Reads and validates a scene from a YAML map; `source` names it in messages (a file, "~" ...).
core::SceneConfig sceneFromYaml(const YAML::Node& root, const std::string& source);
/// Reads and validates a scene file; an unreadable or unparsable file is a ConfigError naming it.
core::SceneConfig loadSceneFile(const std::string& path);
/// A scene file's YAML, unread; an unreadable or unparsable file is a ConfigError naming it.
YAML::Node loadSceneYaml(const std::string& path);
/// The top-level sections of a scene file that hold others' settings, which the scene reader leaves to
/// them: the simulator node's (ros/node_config.h), the co-simulation terrain node's
/// (ros/terrain_node_config.h), the rover's (vehicle/rover_config.h) and the rover node's
/// (ros/rover_node_config.h). One file serves every node.
constexpr const char* kNodeSection = "node";
constexpr const char* kCosimSection = "cosim";
constexpr const char* kRoverSection = "rover";
constexpr const char* kRoverNodeSection = "rover_node";

/// The scene's file paths as the package uses them (dataPath: a relative one under the data
/// directory): terrain.dem.bed_file when the terrain is the DEM's. Throws core::Error naming a path
/// that cannot be resolved.
void resolveDataPaths(core::SceneConfig& scene, const PackageResolver& resolve_package);

/// Every key the scene reader accepts, in the schema's order, with its default (and for a name, the
/// valid names).
std::vector<SceneKey> sceneKeys();

/// A path as the core's checks name it, as the scene's YAML names it: the checks name a few structs
/// by their C++ member (terrain.dem.particle_material.* is terrain.dem.sand.material.*).
std::string schemaPathOf(const std::string& check_path);

/// The scene written back as YAML (every key, for records and for the defaults test).
YAML::Node sceneToYaml(const core::SceneConfig& scene);

}  // namespace io
}  // namespace fedem_terramechanics
