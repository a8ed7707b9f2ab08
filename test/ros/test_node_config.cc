// The node's settings (the scene's `node` section) are read with the scene, checked, and reported
// with the scene's problems at once.
#include <gtest/gtest.h>

#include "fedem_terramechanics/ros/node_config.h"
#include "fedem_terramechanics/ros/terrain_node_config.h"

using namespace fedem_terramechanics;

namespace {
std::string dump(const YAML::Node& n) {
  YAML::Emitter e;
  e << n;
  return e.c_str();
}
std::string problemsOf(const std::string& yaml) {
  try {
    nodeSceneFromYaml(YAML::Load(yaml), "t");
  } catch (const core::ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(NodeConfig, ShippedDefaultEqualsTheStructDefaults) {
  const NodeScene loaded = loadNodeSceneFile(std::string(FEDEM_SOURCE_DIR) + "/config/hard_terrain.yaml");
  EXPECT_EQ(dump(nodeConfigToYaml(loaded.node)), dump(nodeConfigToYaml(NodeConfig{})));
}

TEST(NodeConfig, ReadsItsSectionBesideTheScene) {
  const NodeScene s =
      nodeSceneFromYaml(YAML::Load("node: {lock_step: true, frame_prefix: a/, control_period_s: 0.02}\n"
                                   "rig: {vertical_load_n: 100.0}"),
                        "t");
  EXPECT_TRUE(s.node.lock_step);
  EXPECT_EQ(s.node.frame_prefix, "a/");
  EXPECT_EQ(s.node.control_period_s, 0.02);
  EXPECT_EQ(s.scene.rig.vertical_load_n, 100.0);
}

TEST(NodeConfig, ItsProblemsAndTheScenesAreReportedAtOnce) {
  const std::string m = problemsOf(
      "node: {publish_rate_hz: -1.0, lock_stepp: true, wrench_frame: axle}\nrig: {vertical_load_n: -5.0}");
  EXPECT_NE(m.find("t: node.lock_stepp is not a known parameter"), std::string::npos) << m;
  EXPECT_NE(m.find("t: node.publish_rate_hz = -1 not in (0, 1e5]"), std::string::npos) << m;
  EXPECT_NE(m.find("t: node.wrench_frame = 'axle' not in {hub, wheel}"), std::string::npos) << m;
  EXPECT_NE(m.find("t: rig.vertical_load_n = -5 not in (0, 1e7]"), std::string::npos) << m;
  EXPECT_NE(problemsOf("node: 3").find("t: node must be a map of keys"), std::string::npos);
  EXPECT_NE(problemsOf("node: {checkpoint_period_s: -1.0}")
                .find("t: node.checkpoint_period_s = -1 not in [0, 1e6] s"),
            std::string::npos);
  // The command limits are the rig's: the simulation refuses the commands beyond them.
  EXPECT_NE(problemsOf("node: {max_angular_velocity_rad_s: 10.0}")
                .find("node.max_angular_velocity_rad_s is not a known parameter"),
            std::string::npos);
}

TEST(NodeConfig, ItsKeysAreDocumentedWithTheirRanges) {
  bool stride = false, prefix = false;
  for (const io::SceneKey& k : nodeConfigKeys()) {
    EXPECT_EQ(k.path.rfind("node.", 0), 0u) << k.path;
    if (k.path == "node.cloud_stride") stride = k.type == "integer" && k.valid == "[1, 1e6]";
    if (k.path == "node.frame_prefix") prefix = k.default_value == "\"\"" && k.valid.empty();
  }
  EXPECT_TRUE(stride);
  EXPECT_TRUE(prefix);
}

TEST(TerrainNodeConfig, ReadsItsListsBesideTheSceneAndReportsItsProblemsWithTheScenes) {
  const TerrainNodeScene s = terrainNodeSceneFromYaml(
      YAML::Load("cosim: {body_links: [wheel_fl, wheel_fr], vertical_masses_kg: [10.0, 12.5], "
                 "exchange_period_s: 0.001}\nnode: {lock_step: true}\nrig: {vertical_load_n: 100.0}"),
      "t");
  EXPECT_EQ(s.cosim.body_links, (std::vector<std::string>{"wheel_fl", "wheel_fr"}));
  EXPECT_EQ(s.cosim.verticalMass(1), 12.5);
  EXPECT_EQ(s.cosim.exchange_period_s, 0.001);
  EXPECT_EQ(s.scene.rig.vertical_load_n, 100.0);  // (the node section is the simulator's: left alone)
  std::string problems;
  try {
    terrainNodeSceneFromYaml(
        YAML::Load("cosim: {body_links: wheel, vertical_masses_kg: [1, 2, 3], timeout_s: -1, "
                   "bogus: 1}\nrig: {vertical_load_n: -5}"),
        "t");
  } catch (const core::ConfigError& e) {
    problems = e.what();
  }
  for (const char* says :
       {"cosim.body_links: expected a list of strings", "cosim.vertical_masses_kg = 3 masses",
        "cosim.timeout_s = -1", "cosim.bogus is not a known parameter", "rig.vertical_load_n"})
    EXPECT_NE(problems.find(says), std::string::npos) << says << " in\n" << problems;
  const std::vector<io::SceneKey> keys = terrainNodeConfigKeys();
  ASSERT_FALSE(keys.empty());
  EXPECT_EQ(keys[0].path, "cosim.body_links");
  EXPECT_EQ(keys[0].type, "list of strings");
  EXPECT_EQ(keys[0].default_value, "[wheel]");
}
