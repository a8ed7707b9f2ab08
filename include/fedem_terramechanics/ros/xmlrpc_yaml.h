// Parameter-server values -> YAML, so that rosparam-loaded scenes go through the one YAML loader.
#pragma once

#include <xmlrpcpp/XmlRpcValue.h>
#include <yaml-cpp/yaml.h>

namespace fedem_terramechanics {
namespace ros_conv {

YAML::Node toYaml(XmlRpc::XmlRpcValue& value);

}  // namespace ros_conv
}  // namespace fedem_terramechanics
