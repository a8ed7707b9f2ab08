// The configuration reference (docs/configuration.md), generated from the schemas (io/schema.h) of
// the scene (io/scene_yaml.h) and of the node's settings (ros/node_config.h) and from their range
// checks (their validate()), so that it cannot drift.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "fedem_terramechanics/io/schema.h"

namespace fedem_terramechanics {
namespace io {

/// The unit a key's name carries by the package's convention (`radius_m` is in m), or "" for none.
std::string unitOfKey(const std::string& key);

/// Sets the `valid` of each key that has none to the range its check states (`ranges` as
/// core::ValidationReport::ranges() records them; the first stated for a key wins).
void addRanges(std::vector<SceneKey>& keys, const std::vector<std::pair<std::string, std::string>>& ranges);

/// The scene's keys with their valid ranges: the checks of every terrain model, with the defaults
/// and with their alternatives.
std::vector<SceneKey> sceneReferenceKeys();

/// Each key with its type, unit, default and valid range, as Markdown: a table for each top-level
/// section, in the order the keys come.
std::string configurationReference(const std::vector<SceneKey>& keys);

}  // namespace io
}  // namespace fedem_terramechanics
