// A settings section of a scene file that is not the scene's (a node's `node`, `cosim`, `rover_node`,
// the vehicle's `rover`), read beside the scene: one schema visitor and one validate() per settings
// struct, every problem of the sections and of the scene reported at once.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/io/config_reference.h"
#include "fedem_terramechanics/io/scene_yaml.h"
#include "fedem_terramechanics/io/schema.h"

namespace fedem_terramechanics {
namespace io {

/// Reads `section` of `root` into `settings` (visit(reader, settings), then settings.validate), its
/// problems into `report`.
template <class Settings, class Visit>
void readSettingsSection(const YAML::Node& root, const char* section, Visit visit, Settings& settings,
                         core::ValidationReport& report) {
  if (!root.IsMap()) return;  // (a document that is not a map is the scene reader's to report)
  const YAML::Node& map = root;
  {
    Reader reader(map[section], section, report);
    visit(reader, settings);
  }  // unknown keys are reported when the reader closes
  settings.validate(report);
}

/// Reads the scene from `root` into `scene`; throws one core::ConfigError, prefixed with `source`,
/// listing the problems of `report` (the node's own sections) and of the scene.
void readSceneAfterSections(const YAML::Node& root, const std::string& source,
                            const core::ValidationReport& report, core::SceneConfig& scene);

/// A node's one section and the scene (readSettingsSection, readSceneAfterSections).
template <class Settings, class Visit>
void readSettingsAndScene(const YAML::Node& root, const std::string& source, const char* section, Visit visit,
                          Settings& settings, core::SceneConfig& scene) {
  core::ValidationReport report;
  readSettingsSection(root, section, visit, settings, report);
  readSceneAfterSections(root, source, report, scene);
}

/// The keys of `section` with their types, defaults (those of a default Settings) and valid ranges.
template <class Settings, class Visit>
std::vector<SceneKey> settingsKeys(const char* section, Visit visit) {
  Settings defaults;
  std::vector<SceneKey> keys;
  Documenter d(section, keys);
  visit(d, defaults);
  core::ValidationReport ranges;
  ranges.recordRanges();
  defaults.validate(ranges);
  addRanges(keys, ranges.ranges());
  return keys;
}

}  // namespace io
}  // namespace fedem_terramechanics
