// A node's own settings section of a scene file (`node`, `cosim`), read beside the scene: one schema
// visitor and one validate() per settings struct, every problem of the section and of the scene
// reported at once.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/io/config_reference.h"
#include "fedem_terramechanics/io/scene_yaml.h"
#include "fedem_terramechanics/io/schema.h"

namespace fedem_terramechanics {

/// Reads `section` of `root` into `settings` (visit(reader, settings), then settings.validate), its
/// problems into `report`.
template <class Settings, class Visit>
void readSettingsSection(const YAML::Node& root, const char* section, Visit visit, Settings& settings,
                         core::ValidationReport& report) {
  if (!root.IsMap()) return;  // (a document that is not a map is the scene reader's to report)
  const YAML::Node& map = root;
  {
    io::Reader reader(map[section], section, report);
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
std::vector<io::SceneKey> settingsKeys(const char* section, Visit visit) {
  Settings defaults;
  std::vector<io::SceneKey> keys;
  io::Documenter d(section, keys);
  visit(d, defaults);
  core::ValidationReport ranges;
  ranges.recordRanges();
  defaults.validate(ranges);
  io::addRanges(keys, ranges.ranges());
  return keys;
}

}  // namespace fedem_terramechanics
