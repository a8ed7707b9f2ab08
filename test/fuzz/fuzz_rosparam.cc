// The scene as the node reads it from the parameter server: an XML-RPC value (the form rosparam's
// tree takes on the wire) converted to YAML (ros/xmlrpc_yaml.h) and read as the node's settings and
// the scene, every problem reported as a ConfigError.
#include <xmlrpcpp/XmlRpcValue.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/ros/node_config.h"
#include "fedem_terramechanics/ros/xmlrpc_yaml.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  XmlRpc::XmlRpcValue value;
  int offset = 0;
  if (!value.fromXml(xml, &offset)) return 0;  // not XML-RPC: the parameter server never sends it
  try {
    YAML::Node root = fedem_terramechanics::ros_conv::toYaml(value);
    fedem_terramechanics::nodeSceneFromYaml(root, "parameters");
  } catch (const fedem_terramechanics::core::Error&) {
  }
  return 0;
}
