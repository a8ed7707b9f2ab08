#include "fedem_terramechanics/io/settings_section.h"

namespace fedem_terramechanics {
namespace io {

void readSceneAfterSections(const YAML::Node& root, const std::string& source,
                            const core::ValidationReport& report, core::SceneConfig& scene) {
  std::vector<std::string> problems;
  for (const auto& s : report.problems()) problems.push_back(source + ": " + s);
  try {
    scene = sceneFromYaml(root, source);
  } catch (const core::ConfigError& e) {
    problems.insert(problems.end(), e.problems().begin(), e.problems().end());
  }
  if (!problems.empty()) throw core::ConfigError(problems);
}

}  // namespace io
}  // namespace fedem_terramechanics
