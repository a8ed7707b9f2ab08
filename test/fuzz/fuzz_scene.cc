// A scene file, read as the node reads one: the node's section and the scene's, every problem
// reported as a ConfigError; a scene read is written back and read again to the same scene.
#include <yaml-cpp/yaml.h>

#include "fedem_terramechanics/io/scene_yaml.h"
#include "fedem_terramechanics/ros/node_config.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fedem = fedem_terramechanics;
  const std::string path = fedem_fuzz::writeInput(data, size, ".yaml");
  try {
    const fedem::NodeScene s = fedem::loadNodeSceneFile(path);
    const YAML::Node again = fedem::io::sceneToYaml(s.scene);
    if (YAML::Dump(fedem::io::sceneToYaml(fedem::io::sceneFromYaml(again, "again"))) != YAML::Dump(again))
      std::abort();  // a scene that does not survive its own writing
  } catch (const fedem::core::Error&) {
  }
  return 0;
}
