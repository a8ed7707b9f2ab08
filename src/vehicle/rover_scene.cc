#include "fedem_terramechanics/vehicle/rover_scene.h"

#include "fedem_terramechanics/io/scene_yaml.h"
#include "fedem_terramechanics/io/settings_section.h"

namespace fedem_terramechanics {
namespace vehicle {

namespace {
void visit(io::Reader& v, RoverConfig& c) { visitRoverConfig(v, c); }
}  // namespace

RoverScene roverSceneFromYaml(const YAML::Node& root, const std::string& source) {
  RoverScene out;
  io::readSettingsAndScene(root, source, io::kRoverSection, visit, out.rover, out.scene);
  return out;
}

RoverScene loadRoverSceneFile(const std::string& path) {
  return roverSceneFromYaml(io::loadSceneYaml(path), path);
}

}  // namespace vehicle
}  // namespace fedem_terramechanics
