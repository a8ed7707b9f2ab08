// fedem_terramechanics's exported headers and libraries, used from another package.
#include <fedem_terramechanics/WheelState.h>
#include <fedem_terramechanics/core/error.h>
#include <fedem_terramechanics/core/rig/scene_config.h>
#include <fedem_terramechanics/io/scene_yaml.h>
#include <gtest/gtest.h>

namespace core = fedem_terramechanics::core;

TEST(Downstream, TheCoreLibraryValidatesAScene) {
  core::SceneConfig scene;
  EXPECT_NO_THROW(scene.validate());
  scene.rig.vertical_load_n = -5.0;
  EXPECT_THROW(scene.validate(), core::ConfigError);
}

TEST(Downstream, TheLoaderLibraryReadsYaml) {
  const core::SceneConfig scene =
      fedem_terramechanics::io::sceneFromYaml(YAML::Load("rig: {vertical_load_n: 250.0}"), "test");
  EXPECT_EQ(scene.rig.vertical_load_n, 250.0);
}

TEST(Downstream, TheMessagesAreGenerated) {
  fedem_terramechanics::WheelState state;
  state.drawbar_pull = 1.5;
  EXPECT_EQ(state.drawbar_pull, 1.5);
}
