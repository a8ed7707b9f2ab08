// What the package's nodes share in reading their set-up from the parameter server.
#pragma once

#include <ros/node_handle.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "fedem_terramechanics/io/urdf_wheel.h"

namespace fedem_terramechanics {

/// The node's private parameters as one YAML map (the scene and the node's settings), without the keys
/// that the node or diagnostic_updater write there themselves (~loaded/..., ~diagnostic_period): a
/// respawned node finds them and must not refuse them.
YAML::Node privateParameters(ros::NodeHandle& pnh);
/// package:// URIs through ros::package.
io::PackageResolver packageResolver();
/// The URDF text of robot_description (searched upwards from the node's namespace); throws core::Error
/// naming what to load when there is none.
std::string loadRobotDescription(ros::NodeHandle& pnh);

}  // namespace fedem_terramechanics
