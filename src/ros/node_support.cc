#include "fedem_terramechanics/ros/node_support.h"

#include <ros/package.h>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/ros/xmlrpc_yaml.h"

namespace fedem_terramechanics {

namespace {
const char* const kNotScene[] = {"loaded", "diagnostic_period"};
}

YAML::Node privateParameters(ros::NodeHandle& pnh) {
  XmlRpc::XmlRpcValue params;
  YAML::Node root(YAML::NodeType::Map);
  if (pnh.getParam(pnh.getNamespace(), params)) root = ros_conv::toYaml(params);
  for (const char* key : kNotScene)
    if (root.IsMap()) root.remove(key);
  return root;
}

io::PackageResolver packageResolver() {
  return [](const std::string& pkg) { return ros::package::getPath(pkg); };
}

std::string loadRobotDescription(ros::NodeHandle& pnh) {
  std::string key, xml;
  if (!pnh.searchParam("robot_description", key) || !pnh.getParam(key, xml))
    throw core::Error(
        "no robot_description parameter: load the URDF of the wheels (see launch/sim.launch, "
        "launch/cosim.launch)");
  return xml;
}

}  // namespace fedem_terramechanics
