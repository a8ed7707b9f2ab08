#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "fedem_terramechanics/core/rig/state_file.h"
#include "fedem_terramechanics/core/rig/wheel_simulation.h"

using namespace fedem_terramechanics::core;

namespace {
WheelGeometry wheel() {
  WheelGeometry w;
  w.mesh = makeCylinderMesh(w.radius_m, w.width_m, 32, 2);
  return w;
}
std::string tmpPath(const char* name) { return ::testing::TempDir() + name; }
std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
void spit(const std::string& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }
}  // namespace

// The rig on the hard strip: its state, its report and the strip's contact springs come back, and
// the restored run goes on bit for bit.
TEST(StateFile, ARestoredRunGoesOnBitForBit) {
  WheelSimulation a(SceneConfig{}, wheel());
  a.setCommand({3.0, 0.2});
  a.advanceTo(0.8);
  const std::string path = tmpPath("rig_state.bin");
  saveSimulationState(path, a, "scene-1");
  WheelSimulation b(SceneConfig{}, wheel());
  loadSimulationState(path, b, "scene-1");
  EXPECT_EQ(b.state().step, a.state().step);
  EXPECT_EQ(b.state().phase, a.state().phase);
  EXPECT_EQ(b.state().command.angular_velocity_rad_s, 3.0);
  EXPECT_EQ(b.report().force_n, a.report().force_n);
  a.advanceTo(1.2);
  b.advanceTo(1.2);
  EXPECT_EQ(b.state().step, a.state().step);
  EXPECT_EQ(b.state().x_m, a.state().x_m);
  EXPECT_EQ(b.state().z_m, a.state().z_m);
  EXPECT_EQ(b.state().vz_m_s, a.state().vz_m_s);
  EXPECT_EQ(b.report().force_n, a.report().force_n);  // the springs came back too
  EXPECT_EQ(b.report().torque_nm, a.report().torque_nm);
}

TEST(StateFile, RefusesTruncatedCorruptMismatchedAndMissingFiles) {
  WheelSimulation a(SceneConfig{}, wheel());
  const std::string path = tmpPath("rig_state2.bin");
  saveSimulationState(path, a, "scene-1");
  const std::string good = slurp(path);
  auto expectError = [&](const std::string& contents, const std::string& fingerprint, const char* needle) {
    spit(path, contents);
    try {
      loadSimulationState(path, a, fingerprint);
      ADD_FAILURE() << "accepted: " << needle;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expectError(good.substr(0, good.size() - 3), "scene-1", "truncated");
  expectError(good.substr(0, 10), "scene-1", "truncated");
  std::string flipped = good;
  flipped[good.size() - 5] ^= 0x40;
  expectError(flipped, "scene-1", "corrupt");
  std::string version = good;
  version[8] = 99;
  expectError(version, "scene-1", "format version 99");
  expectError("not a state file at all, just text", "scene-1", "bad magic");
  expectError(good, "scene-2", "another scene");
  EXPECT_THROW(loadSimulationState(tmpPath("no_such_file.bin"), a, "scene-1"), Error);
}

namespace {
// A payload with a right checksum (another program's file, or an edited one), with the rig's x as given.
void writeRigState(const std::string& path, const char* kind, const char* model, double x) {
  ByteWriter w;
  w.str(kind);
  w.str("scene-1");
  w.str(model);
  w.i64(10);
  for (int k = 0; k < 10; ++k) w.f64(k == 1 ? x : 0.0);
  w.u64(0);
  writeStateFile(path, w.bytes());
}
void expectRefused(const std::string& path, WheelSimulation& sim, const std::string& needle) {
  try {
    loadSimulationState(path, sim, "scene-1");
    ADD_FAILURE() << "accepted: " << needle;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(StateFile, ARigStateThatIsNotFiniteOrOfAnotherTerrainIsRefused) {
  const std::string path = tmpPath("rig_state_nan.bin");
  WheelSimulation a(SceneConfig{}, wheel());
  ASSERT_EQ(a.terrain().modelName(), "rigid");
  writeRigState(path, "wheel_simulation", "rigid", NAN);
  expectRefused(path, a, "state file '" + path + "': a rig state value is not finite");
  writeRigState(path, "wheel_simulation", "dem", 0.0);
  expectRefused(path, a, "holds a 'dem' terrain, this scene's is 'rigid'");
  writeRigState(path, "rig", "rigid", 0.0);
  expectRefused(path, a, "does not hold a wheel simulation's state");
  writeRigState(path, "wheel_simulation", "rigid", 0.0);  // no report, no springs
  expectRefused(path, a, "truncated");
  EXPECT_EQ(a.state().step, 0);  // and the simulation is as it was
}

TEST(StateFile, ADeviceIsRefusedNotRead) {
  try {
    readStateFile("/dev/zero");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("state file '/dev/zero' is not a regular file (a device"),
              std::string::npos)
        << e.what();
  }
}

TEST(StateFile, WritesAtomically) {
  WheelSimulation a(SceneConfig{}, wheel());
  const std::string path = tmpPath("rig_state3.bin");
  saveSimulationState(path, a, "x");
  std::ifstream tmp(path + ".tmp");
  EXPECT_FALSE(tmp.good());  // the temporary was renamed into place
  EXPECT_THROW(saveSimulationState("/nonexistent_dir/state.bin", a, "x"), Error);
}
