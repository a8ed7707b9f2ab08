#include <dirent.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "fedem_terramechanics/io/scene_yaml.h"

using namespace fedem_terramechanics;

namespace {
const std::string kSrc = FEDEM_SOURCE_DIR;
std::string dump(const YAML::Node& n) {
  YAML::Emitter e;
  e << n;
  return e.c_str();
}
}  // namespace

TEST(SceneYaml, ShippedDefaultEqualsTheStructDefaults) {
  const core::SceneConfig loaded = io::loadSceneFile(kSrc + "/config/hard_terrain.yaml");
  EXPECT_EQ(dump(io::sceneToYaml(loaded)), dump(io::sceneToYaml(core::SceneConfig{})));
}

TEST(SceneYaml, EveryShippedConfigLoads) {
  DIR* d = opendir((kSrc + "/config").c_str());
  ASSERT_NE(d, nullptr);
  int n = 0;
  while (dirent* e = readdir(d)) {
    const std::string name = e->d_name;
    if (name.size() > 5 && name.substr(name.size() - 5) == ".yaml") {
      EXPECT_NO_THROW(io::loadSceneFile(kSrc + "/config/" + name)) << name;
      ++n;
    }
  }
  closedir(d);
  EXPECT_GE(n, 1);
}

TEST(SceneYaml, AllProblemsAreReportedAtOnceWithPathValueAndRange) {
  try {
    io::loadSceneFile(kSrc + "/test/fixtures/config/scene_invalid.yaml");
    FAIL() << "accepted an invalid scene";
  } catch (const core::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("integrator.time_stepp_s is not a known parameter (line 8)"), std::string::npos) << m;
    EXPECT_NE(m.find("rig.mode: unknown rig mode 'sideways' (valid: slip, free)"), std::string::npos) << m;
    EXPECT_NE(m.find("rig.vertical_load_n = -5 not in (0, 1e7]"), std::string::npos) << m;
    EXPECT_NE(m.find("wheel.material.poisson_ratio = 0.7 not in [0, 0.5)"), std::string::npos) << m;
    EXPECT_EQ(e.problems().size(), 4u) << m;
  }
  YAML::Node n = YAML::Load("rig: {vertical_load_n: -5.0}\nwheel: {material: {poisson_ratio: 0.7}}");
  try {
    io::sceneFromYaml(n, "inline");
    FAIL();
  } catch (const core::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("inline: rig.vertical_load_n = -5 not in (0, 1e7]"), std::string::npos) << m;
    EXPECT_NE(m.find("inline: wheel.material.poisson_ratio = 0.7 not in [0, 0.5)"), std::string::npos) << m;
    EXPECT_EQ(e.problems().size(), 2u);
  }
}

TEST(SceneYaml, AProblemOfTheSandIsNamedByItsYamlKey) {
  YAML::Node n = YAML::Load(
      "terrain:\n  model: dem\n  dem:\n    bed_file: x.fedembed\n"
      "    sand: {material: {youngs_modulus_pa: -1.0}, contact: {friction: 20.0}}");
  try {
    io::sceneFromYaml(n, "inline");
    FAIL();
  } catch (const core::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("inline: terrain.dem.sand.material.youngs_modulus_pa = -1"), std::string::npos) << m;
    EXPECT_NE(m.find("inline: terrain.dem.sand.contact.friction = 20"), std::string::npos) << m;
    EXPECT_EQ(m.find("particle_"), std::string::npos) << m;
  }
}

TEST(SceneYaml, WrongTypesAndNaNAreNamed) {
  try {
    io::sceneFromYaml(YAML::Load("rig: {vertical_load_n: heavy}\nintegrator: {time_step_s: .nan}\nguards: 3"),
                      "t");
    FAIL();
  } catch (const core::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("rig.vertical_load_n = 'heavy': expected a number"), std::string::npos) << m;
    EXPECT_NE(m.find("guards must be a map of keys"), std::string::npos) << m;
  }
  try {
    io::sceneFromYaml(YAML::Load("integrator: {time_step_s: .nan}"), "t");
    FAIL();
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("integrator.time_step_s = nan not in (0, 1]"), std::string::npos)
        << e.what();
  }
}

TEST(SceneYaml, TheNodeSectionIsLeftToTheNode) {
  // The tools read the node's scene files: its section is not theirs to check (ros/node_config.h).
  const core::SceneConfig s = io::sceneFromYaml(
      YAML::Load("node: {lock_step: true, anything: 1}\nrig: {vertical_load_n: 100.0}"), "t");
  EXPECT_EQ(s.rig.vertical_load_n, 100.0);
  for (const auto& k : io::sceneKeys()) EXPECT_NE(k.path.rfind("node.", 0), 0u) << k.path;
}

TEST(SceneYaml, TheRigsCommandLimitsAreChecked) {
  try {
    io::sceneFromYaml(YAML::Load("rig: {max_angular_velocity_rad_s: 0.0, max_linear_velocity_m_s: .inf}"),
                      "t");
    FAIL();
  } catch (const core::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("t: rig.max_angular_velocity_rad_s = 0 not in (0, 1e4]"), std::string::npos) << m;
    EXPECT_NE(m.find("t: rig.max_linear_velocity_m_s = inf not in (0, 1e3]"), std::string::npos) << m;
  }
}

TEST(SceneYaml, AKeyThatIsNotANameIsReportedNotFatal) {
  // Keys that are sequences, maps or null are reported by the readers (converting one to a name throws).
  for (const auto& [yaml, expected] :
       {std::pair<const char*, const char*>{"? :", "t: the document has a key that is not a name"},
        {"rig: {[a]: 1}", "t: rig has a key that is not a name (line 1)"},
        {"terrain: {dem: {? {x: 1} : 2}}", "t: terrain.dem has a key that is not a name"}}) {
    try {
      io::sceneFromYaml(YAML::Load(yaml), "t");
      ADD_FAILURE() << "accepted " << yaml;
    } catch (const core::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << yaml << ": " << e.what();
    }
  }
}

TEST(SceneYaml, MissingOrUnparsableFileIsNamed) {
  EXPECT_THROW(io::loadSceneFile("/no/such/scene.yaml"), core::ConfigError);
  EXPECT_THROW(io::loadSceneFile("/dev/zero"), core::ConfigError);  // read without end otherwise
  const std::string bad = ::testing::TempDir() + "bad.yaml";
  FILE* f = fopen(bad.c_str(), "w");
  fputs("rig: {vertical_load_n: [1, 2\n", f);
  fclose(f);
  try {
    io::loadSceneFile(bad);
    FAIL();
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("not valid YAML"), std::string::npos);
  }
}

TEST(SceneYaml, TheSandBinSectionReadsListsAndNestedSections) {
  const core::SceneConfig s =
      io::sceneFromYaml(YAML::Load("terrain:\n  model: dem\n  dem:\n    bed_file: beds/small.fedembed\n"
                                   "    bin_lo_m: [0.5, -0.24, -0.1]\n    bin_hi_m: [1.5, 0.24, 0.0]\n"
                                   "    sand: {material: {youngs_modulus_pa: 1.0e8}, contact: {friction: "
                                   "0.5, rolling_friction: 0.1, rolling_model: elastic_plastic, "
                                   "rolling_damping_ratio: 0.2}}\n"
                                   "    time_step_s: 1.0e-5\n"),
                        "t");
  EXPECT_EQ(s.terrain.dem.bed_file, "beds/small.fedembed");
  EXPECT_EQ(s.terrain.dem.bin_lo, Eigen::Vector3d(0.5, -0.24, -0.1));
  EXPECT_EQ(s.terrain.dem.dem.particle_material.youngs_modulus_pa, 1e8);
  EXPECT_EQ(s.terrain.dem.dem.particle_contact.rolling_friction, 0.1);
  EXPECT_EQ(s.terrain.dem.dem.particle_contact.rolling_model, core::RollingModel::kElasticPlastic);
  EXPECT_EQ(s.terrain.dem.dem.particle_contact.rolling_damping_ratio, 0.2);
  try {
    io::sceneFromYaml(YAML::Load("terrain: {model: dem, dem: {bed_file: b, sand: {contact: {rolling_model: "
                                 "spring, rolling_damping_ratio: 2}}}}"),
                      "t");
    FAIL();
  } catch (const core::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("terrain.dem.sand.contact.rolling_model"), std::string::npos) << m;
    EXPECT_NE(m.find("valid: constant_torque, elastic_plastic"), std::string::npos) << m;
  }
  try {
    io::sceneFromYaml(YAML::Load("terrain: {model: dem, dem: {bin_lo_m: [1, 2]}}"), "t");
    FAIL();
  } catch (const core::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("terrain.dem.bin_lo_m: expected a list of three numbers"), std::string::npos) << m;
    EXPECT_NE(m.find("terrain.dem.bed_file"), std::string::npos) << m;  // and the missing bed, at once
  }
}
