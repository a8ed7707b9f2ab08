// The visitors of a settings schema. A schema is written once, as a function template that names
// every field of a settings struct in order (`v.field("key", s.key)`, `v.enumField(...)`,
// `v.section("name", [&](V& c) { ... })`), and each visitor gives it one meaning: Reader reads YAML
// into the struct (every problem recorded with its key path, unknown keys reported), Writer writes
// the struct back as YAML, Documenter lists its keys with their types and defaults. The scene's
// schema is in src/io/scene_yaml.cc; the node's settings have their own (ros/node_config.h).
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/io/yaml_reader.h"

namespace fedem_terramechanics {
namespace io {

/// One key of a schema.
struct SceneKey {
  std::string path;           ///< e.g. "rig.vertical_load_n"
  std::string type;           ///< number, integer, bool, string, name, 3 numbers
  std::string default_value;  ///< the struct default, as YAML
  std::string valid;          ///< the valid names or range; empty when nothing is checked
};

class Reader {
 public:
  Reader(const YAML::Node& node, const std::string& path, core::ValidationReport& r)
      : map_(std::make_unique<YamlMap>(node, path, r)), path_(path), report_(r) {}
  template <typename T>
  void field(const char* key, T& value) {
    map_->get(key, value);
  }
  template <typename E>
  void enumField(const char* key, E& value, E (*parse)(const std::string&), const char* (*)(E)) {
    map_->getEnum(key, value, parse);
  }
  template <typename F>
  void section(const char* key, F&& f) {
    Reader child(map_->childNode(key), map_->keyPath(key), report_);
    f(child);
  }
  /// A key another reader reads: not reported as unknown here.
  void leave(const char* key) { map_->claim(key); }

 private:
  std::unique_ptr<YamlMap> map_;
  std::string path_;
  core::ValidationReport& report_;
};

class Writer {
 public:
  explicit Writer(YAML::Node node) : node_(node) {}
  template <typename T>
  void field(const char* key, T& value) {
    node_[key] = value;
  }
  void field(const char* key, Eigen::Vector3d& value) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (int k = 0; k < 3; ++k) seq.push_back(value[k]);
    seq.SetStyle(YAML::EmitterStyle::Flow);
    node_[key] = seq;
  }
  template <typename E>
  void enumField(const char* key, E& value, E (*)(const std::string&), const char* (*name)(E)) {
    node_[key] = std::string(name(value));
  }
  template <typename F>
  void section(const char* key, F&& f) {
    Writer child(node_[key]);
    f(child);
  }

 private:
  YAML::Node node_;
};

// Lists every key with its type and default (the scene's defaults as the schema writes them).
class Documenter {
 public:
  Documenter(std::string path, std::vector<SceneKey>& out) : path_(std::move(path)), out_(out) {}
  template <typename T>
  void field(const char* key, T& value) {
    add(key, typeName(value), value);
  }
  void field(const char* key, Eigen::Vector3d& value) { add(key, "3 numbers", value); }
  template <typename E>
  void enumField(const char* key, E& value, E (*parse)(const std::string&), const char* (*name)(E)) {
    std::string valid;
    try {
      parse("");
    } catch (const core::Error& e) {  // the parser's own message lists the valid names
      const std::string m = e.what();
      const auto at = m.find("valid: ");
      if (at != std::string::npos) valid = "{" + m.substr(at + 7, m.find(')', at) - at - 7) + "}";
    }
    add(key, "name", std::string(name(value)), valid);
  }
  template <typename F>
  void section(const char* key, F&& f) {
    Documenter child(path_.empty() ? key : path_ + "." + key, out_);
    f(child);
  }

 private:
  static const char* typeName(double) { return "number"; }
  static const char* typeName(int) { return "integer"; }
  static const char* typeName(unsigned) { return "integer"; }
  static const char* typeName(bool) { return "bool"; }
  static const char* typeName(const std::string&) { return "string"; }
  static const char* typeName(const std::vector<std::string>&) { return "list of strings"; }
  static const char* typeName(const std::vector<double>&) { return "list of numbers"; }
  static std::string text(double v) {
    std::ostringstream s;
    s.precision(10);
    s << v;
    return s.str();
  }
  static std::string text(const Eigen::Vector3d& v) {
    return "[" + text(v.x()) + ", " + text(v.y()) + ", " + text(v.z()) + "]";
  }
  static std::string text(const std::string& v) { return v.empty() ? "\"\"" : v; }
  template <typename T>
  static std::string text(const std::vector<T>& v) {
    std::string s;
    for (const T& x : v) s += (s.empty() ? "" : ", ") + text(x);
    return "[" + s + "]";
  }
  static std::string text(bool v) { return v ? "true" : "false"; }
  static std::string text(int v) { return std::to_string(v); }
  static std::string text(unsigned v) { return std::to_string(v); }
  template <typename T>
  void add(const char* key, const char* type, const T& value, const std::string& range = "") {
    out_.push_back({path_.empty() ? key : path_ + "." + key, type, text(value), range});
  }

  std::string path_;
  std::vector<SceneKey>& out_;
};

}  // namespace io
}  // namespace fedem_terramechanics
