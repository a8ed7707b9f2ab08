#include "fedem_terramechanics/io/yaml_reader.h"

#include <cmath>
#include <limits>

namespace fedem_terramechanics {
namespace io {

std::string yamlWhere(const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.line < 0) return "";
  return " (line " + std::to_string(m.line + 1) + ")";
}

YamlMap::YamlMap(const YAML::Node& node, std::string path, core::ValidationReport& report)
    : node_(node), path_(std::move(path)), report_(report) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    report_.add(name() + " must be a map of keys" + yamlWhere(node_));
    node_ = YAML::Node();
  }
}

YamlMap::~YamlMap() {
  if (!node_ || !node_.IsMap()) return;
  // (A destructor must not throw: a key that is not a plain name, `[a]: 1` or `? :`, is reported as
  // such instead of converted.)
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) {
      report_.add(name() + " has a key that is not a name" + yamlWhere(kv.first));
      continue;
    }
    const std::string& key = kv.first.Scalar();
    if (!used_.count(key))
      report_.add(keyPath(key.c_str()) + " is not a known parameter" + yamlWhere(kv.first));
  }
}

bool YamlMap::getScalar(const char* key, const char* expected,
                        const std::function<void(const YAML::Node&)>& read) {
  used_.insert(key);
  if (!node_ || !node_.IsMap()) return false;
  const YAML::Node n = node_[key];
  if (!n) return false;
  if (!n.IsScalar()) {
    report_.add(keyPath(key) + ": expected " + expected + yamlWhere(n));
    return false;
  }
  try {
    read(n);
    return true;
  } catch (const YAML::Exception&) {
    report_.add(keyPath(key) + " = '" + n.Scalar() + "': expected " + expected + yamlWhere(n));
    return false;
  }
}

void YamlMap::get(const char* key, double& value) {
  getScalar(key, "a number", [&](const YAML::Node& n) {
    const std::string s = n.Scalar();
    // yaml-cpp reads ".nan"/".inf"; rosparam hands over "nan" too: keep them so validation names them.
    if (s == "nan" || s == "NaN") {
      value = std::numeric_limits<double>::quiet_NaN();
      return;
    }
    value = n.as<double>();
  });
}

void YamlMap::get(const char* key, int& value) {
  getScalar(key, "an integer", [&](const YAML::Node& n) { value = n.as<int>(); });
}

void YamlMap::get(const char* key, unsigned& value) {
  getScalar(key, "a non-negative integer", [&](const YAML::Node& n) { value = n.as<unsigned>(); });
}

void YamlMap::get(const char* key, bool& value) {
  getScalar(key, "true or false", [&](const YAML::Node& n) { value = n.as<bool>(); });
}

void YamlMap::get(const char* key, std::string& value) {
  getScalar(key, "a string", [&](const YAML::Node& n) { value = n.as<std::string>(); });
}

void YamlMap::get(const char* key, Eigen::Vector3d& value) {
  used_.insert(key);
  if (!node_ || !node_.IsMap()) return;
  const YAML::Node n = node_[key];
  if (!n) return;
  if (!n.IsSequence() || n.size() != 3) {
    report_.add(keyPath(key) + ": expected a list of three numbers" + yamlWhere(n));
    return;
  }
  try {
    for (int k = 0; k < 3; ++k) value[k] = n[k].as<double>();
  } catch (const YAML::Exception&) {
    report_.add(keyPath(key) + ": expected a list of three numbers" + yamlWhere(n));
  }
}

template <typename T>
void YamlMap::getList(const char* key, const char* expected, std::vector<T>& value) {
  used_.insert(key);
  if (!node_ || !node_.IsMap()) return;
  const YAML::Node n = node_[key];
  if (!n) return;
  std::vector<T> items;
  bool ok = n.IsSequence();
  for (std::size_t k = 0; ok && k < n.size(); ++k) {
    ok = n[k].IsScalar();
    try {
      if (ok) items.push_back(n[k].as<T>());
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  if (ok)
    value = items;
  else
    report_.add(keyPath(key) + ": expected " + expected + yamlWhere(n));
}

void YamlMap::get(const char* key, std::vector<std::string>& value) {
  getList(key, "a list of strings", value);
}

void YamlMap::get(const char* key, std::vector<double>& value) { getList(key, "a list of numbers", value); }

YAML::Node YamlMap::childNode(const char* key) {
  used_.insert(key);
  if (!node_ || !node_.IsMap()) return YAML::Node();
  return node_[key];
}

}  // namespace io
}  // namespace fedem_terramechanics
