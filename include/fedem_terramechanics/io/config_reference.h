// The configuration reference (docs/configuration.md), generated from the scene's own schema
// (io/scene_yaml.h) and its range checks (core::SceneConfig::validate), so that it cannot drift.
#pragma once

#include <string>

namespace fedem_terramechanics {
namespace io {

/// The unit a key's name carries by the package's convention (`radius_m` is in m), or "" for none.
std::string unitOfKey(const std::string& key);

/// Every scene key with its type, unit, default and valid range, as Markdown.
std::string configurationReference();

}  // namespace io
}  // namespace fedem_terramechanics
