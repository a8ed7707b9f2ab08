// A rover's scene file: the scene (terrain, integrator, guards) and its `rover` section, read together
// (every problem of either reported at once), for the tools that run a rover without ROS.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "fedem_terramechanics/core/rig/scene_config.h"
#include "fedem_terramechanics/vehicle/rover_config.h"

namespace fedem_terramechanics {
namespace vehicle {

struct RoverScene {
  RoverConfig rover;
  core::SceneConfig scene;
};

/// Throws core::ConfigError naming every problem, prefixed with `source`.
RoverScene roverSceneFromYaml(const YAML::Node& root, const std::string& source);
RoverScene loadRoverSceneFile(const std::string& path);

}  // namespace vehicle
}  // namespace fedem_terramechanics
