#include "fedem_terramechanics/ros/xmlrpc_yaml.h"

#include <cmath>
#include <sstream>

namespace fedem_terramechanics {
namespace ros_conv {

YAML::Node toYaml(XmlRpc::XmlRpcValue& v) {
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeStruct: {
      YAML::Node n(YAML::NodeType::Map);
      for (auto& kv : v) n[kv.first] = toYaml(kv.second);
      return n;
    }
    case XmlRpc::XmlRpcValue::TypeArray: {
      YAML::Node n(YAML::NodeType::Sequence);
      for (int i = 0; i < v.size(); ++i) n.push_back(toYaml(v[i]));
      return n;
    }
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return YAML::Node(static_cast<bool>(v));
    case XmlRpc::XmlRpcValue::TypeInt:
      return YAML::Node(static_cast<int>(v));
    case XmlRpc::XmlRpcValue::TypeDouble: {
      const double d = static_cast<double>(v);
      if (std::isnan(d)) return YAML::Node("nan");
      if (std::isinf(d)) return YAML::Node(d > 0 ? ".inf" : "-.inf");
      std::ostringstream s;
      s.precision(17);
      s << d;
      return YAML::Node(s.str());
    }
    case XmlRpc::XmlRpcValue::TypeString:
      return YAML::Node(static_cast<std::string>(v));
    default:
      return YAML::Node();
  }
}

}  // namespace ros_conv
}  // namespace fedem_terramechanics
