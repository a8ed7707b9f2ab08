// Reads one YAML map into plain struct fields, recording every problem with its full key path,
// and rejecting keys that no field claims.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "fedem_terramechanics/core/error.h"

namespace fedem_terramechanics {
namespace io {

class YamlMap {
 public:
  /// `node` may be null (absent section: every field keeps its default).
  YamlMap(const YAML::Node& node, std::string path, core::ValidationReport& report);
  /// Reports the keys that no get()/child() asked for.
  ~YamlMap();
  YamlMap(const YamlMap&) = delete;
  YamlMap& operator=(const YamlMap&) = delete;

  void get(const char* key, double& value);
  void get(const char* key, int& value);
  void get(const char* key, unsigned& value);
  void get(const char* key, bool& value);
  void get(const char* key, std::string& value);
  /// A sequence of three numbers, e.g. [1.5, 0.48, 0.28].
  void get(const char* key, Eigen::Vector3d& value);
  /// A sequence of strings, e.g. [wheel_fl, wheel_fr]; of numbers, e.g. [12.5, 12.5].
  void get(const char* key, std::vector<std::string>& value);
  void get(const char* key, std::vector<double>& value);
  /// A string key turned into an enum by `parse`, which throws core::Error on an unknown name.
  template <typename E>
  void getEnum(const char* key, E& value, E (*parse)(const std::string&)) {
    std::string name;
    if (!getScalar(key, "a name", [&](const YAML::Node& n) { name = n.as<std::string>(); })) return;
    try {
      value = parse(name);
    } catch (const core::Error& e) {
      report_.add(keyPath(key) + ": " + e.what());
    }
  }
  /// Marks `key` as read elsewhere, so that it is not reported as unknown.
  void claim(const char* key) { used_.insert(key); }
  /// The sub-map at `key` (absent: an empty map).
  YAML::Node childNode(const char* key);
  std::string keyPath(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
  /// The map itself, for messages: its key path, or "the document" at the top.
  std::string name() const { return path_.empty() ? "the document" : path_; }
  core::ValidationReport& report() { return report_; }

 private:
  bool getScalar(const char* key, const char* expected, const std::function<void(const YAML::Node&)>& read);
  template <typename T>
  void getList(const char* key, const char* expected, std::vector<T>& value);

  YAML::Node node_;
  std::string path_;
  core::ValidationReport& report_;
  std::set<std::string> used_;
};

/// Where a node came from, for messages: " (line N)" or "".
std::string yamlWhere(const YAML::Node& node);

}  // namespace io
}  // namespace fedem_terramechanics
