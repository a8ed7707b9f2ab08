// A scene file, read as the node reads one: the node's section and the scene's, every problem
// reported as a ConfigError; a scene read is written back and read again to the same scene.
#include <yaml-cpp/yaml.h>

#include "fedem_terramechanics/io/scene_yaml.h"
#include "fedem_terramechanics/ros/node_config.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace io = fedem_terramechanics::io;
  return fedem_fuzz::readAsFile(data, size, ".yaml", [](const std::string& path) {
    const YAML::Node again = io::sceneToYaml(fedem_terramechanics::loadNodeSceneFile(path).scene);
    // A scene that was read must survive its own writing: read again, the same scene.
    try {
      if (YAML::Dump(io::sceneToYaml(io::sceneFromYaml(again, "again"))) != YAML::Dump(again)) std::abort();
    } catch (const fedem_terramechanics::core::Error&) {
      std::abort();
    }
  });
}
