// The Wong-Reece model against closed forms, its trends, its domain, and the rig on it.
#include <gtest/gtest.h>

#include <cmath>

#include "../test_wheels.h"
#include "fedem_terramechanics/core/rig/wheel_metrics.h"
#include "fedem_terramechanics/core/rig/wheel_simulation.h"
#include "fedem_terramechanics/core/terrain/wong_reece.h"

using namespace fedem_terramechanics::core;

namespace {
constexpr double kR = 0.16, kB = 0.15, kLoad = 1295.0;

// A linear soil (n = 1) whose stress peak sits at the bottom (theta_m -> 0): the static vertical
// force is then r b k [theta_1 / 2 - sin(2 theta_1) / 4] with k = (k_c / b + k_phi) r. (The rear
// region shrinks to a jump at theta = 0, which the quadrature resolves to O(h).)
WongReeceSoil linearSoil() {
  WongReeceSoil s = wongReeceSoilPreset("lete_sand");
  s.n = 1.0;
  s.c1 = 1e-9;
  s.c2 = 0.0;
  return s;
}

SceneConfig wongReeceScene(const std::string& soil) {
  SceneConfig scene;
  scene.terrain.model = "wong_reece";
  scene.terrain.wong_reece.soil = soil;
  scene.terrain.rigid.x_start_m = -1.0;  // the strip ends where the soil begins (x = 0.5)
  scene.terrain.wong_reece.x_start_m = 0.5;
  scene.rig.initial_x_m = 1.0;  // on the soil from the start
  scene.integrator.time_step_s = 1e-4;
  return scene;
}
}  // namespace

TEST(WongReece, StaticVerticalForceMatchesTheClosedFormOfALinearSoil) {
  const WongReeceSoil soil = linearSoil();
  for (double z : {0.005, 0.02, 0.06}) {
    const double th1 = std::acos(1.0 - z / kR);
    const double k = (soil.k_c / kB + soil.k_phi) * kR;
    const double exact = kR * kB * k * (0.5 * th1 - 0.25 * std::sin(2.0 * th1));
    const WongReeceForces f = wongReeceForces(soil, kR, kB, z, 0.0, false, 20000);
    EXPECT_NEAR(f.vertical_n, exact, 1e-4 * exact) << "z = " << z;
    EXPECT_NEAR(f.entry_angle_rad, th1, 1e-15);
    EXPECT_EQ(f.torque_nm, 0.0);  // no shear at rest
  }
}

TEST(WongReece, SinkageSolvesTheForceBalanceAndAgreesWithBekkersClosedForm) {
  const WongReeceSoil soil = wongReeceSoilPreset("lete_sand");
  const double z = wongReeceSinkage(soil, kR, kB, kLoad, 0.0, false);
  EXPECT_NEAR(wongReeceForces(soil, kR, kB, z, 0.0, false).vertical_n, kLoad, 1e-6 * kLoad);
  // Bekker's closed form takes the contact as a shallow chord with the peak at the bottom.
  WongReeceSoil peak_at_bottom = soil;
  peak_at_bottom.c1 = 1e-9;
  const double z_bottom = wongReeceSinkage(peak_at_bottom, kR, kB, kLoad, 0.0, false);
  EXPECT_NEAR(z_bottom, bekkerStaticSinkage(soil, kR, kB, kLoad), 0.05 * z_bottom);
}

TEST(WongReece, DrawbarPullAndSinkageRiseWithSlip) {
  const WongReeceSoil soil = wongReeceSoilPreset("lete_sand");
  double dp_prev = -INFINITY, z_prev = 0.0, t_prev = 0.0;
  for (double s = 0.0; s <= 0.6 + 1e-9; s += 0.1) {
    const double z = wongReeceSinkage(soil, kR, kB, kLoad, s);
    const WongReeceForces f = wongReeceForces(soil, kR, kB, z, s);
    EXPECT_GT(f.drawbar_pull_n, dp_prev) << "s = " << s;
    EXPECT_GT(f.torque_nm, t_prev) << "s = " << s;
    EXPECT_LE(f.resistance_n, 0.0);
    EXPECT_NEAR(f.drawbar_pull_n, f.gross_traction_n + f.resistance_n, 1e-9 * std::abs(f.gross_traction_n));
    EXPECT_GT(f.max_stress_angle_rad, 0.0);
    EXPECT_LT(f.max_stress_angle_rad, f.entry_angle_rad);
    dp_prev = f.drawbar_pull_n;
    t_prev = f.torque_nm;
    EXPECT_GE(z, z_prev - 1e-12);
    z_prev = z;
  }
}

TEST(WongReece, OutsideItsDomainItSaysSo) {
  const WongReeceSoil soil = wongReeceSoilPreset("dry_sand");
  try {
    wongReeceSinkage(soil, kR, kB, 1e7, 0.2);
    FAIL() << "a load far beyond the soil was carried";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot carry"), std::string::npos) << e.what();
  }
  EXPECT_THROW(wongReeceForces(soil, kR, kB, 1.5 * kR, 0.2), Error);
  EXPECT_THROW(wongReeceForces(soil, kR, kB, 0.02, -0.3), Error);
  EXPECT_THROW(wongReeceForces(soil, kR, kB, 0.02, 1.2), Error);
  try {
    wongReeceSoilPreset("clay");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("dry_sand, lete_sand, lunar_simulant"), std::string::npos)
        << e.what();
  }
  ValidationReport r;
  WongReeceSoil bad = soil;
  bad.c1 = 0.8;
  bad.c2 = 0.5;  // theta_m would pass theta_1
  bad.validate("soil", r);
  EXPECT_FALSE(r.ok());
}

TEST(WongReeceTerrain, TheRigSettlesAtTheSinkageOfTheForceBalanceAndDrivesAtTheModelsPull) {
  const SceneConfig scene = wongReeceScene("lete_sand");
  WheelSimulation sim(scene, test_support::rigWheel());
  sim.advanceTo(1.0);
  ASSERT_EQ(sim.state().phase, RigPhase::kDriving);
  const WongReeceSoil soil = wongReeceSoilPreset("lete_sand");
  const double z_static = wongReeceSinkage(soil, kR, kB, kLoad, 0.0, false);
  EXPECT_NEAR(sim.report().sinkage_m, z_static, 0.01 * z_static);
  EXPECT_NEAR(sim.report().normal_force_n, kLoad, 0.01 * kLoad);
  const double s = 0.3;
  sim.setCommand({5.0, linearVelocityForSlip(kR, 5.0, s)});
  sim.advanceTo(sim.state().time_s + 0.6);
  const double z = wongReeceSinkage(soil, kR, kB, kLoad, s);
  const WongReeceForces f = wongReeceForces(soil, kR, kB, z, s);
  EXPECT_NEAR(sim.report().slip, s, 1e-9);
  EXPECT_NEAR(sim.report().sinkage_m, z, 0.01 * z);
  EXPECT_NEAR(sim.report().normal_force_n, kLoad, 0.01 * kLoad);
  EXPECT_NEAR(sim.report().drawbar_pull_n, f.drawbar_pull_n, 0.02 * std::abs(f.drawbar_pull_n) + 1.0);
  EXPECT_NEAR(sim.report().driving_torque_nm, f.torque_nm, 0.02 * f.torque_nm);
}

TEST(WongReeceTerrain, ALoadTheSoilCannotCarryIsRefusedAtSetUp) {
  // Dry sand does not carry the seed's 1295 N on this 0.32 x 0.15 m wheel within half its radius.
  SceneConfig scene = wongReeceScene("dry_sand");
  try {
    WheelSimulation sim(scene, test_support::rigWheel());
    FAIL() << "accepted a load the soil cannot carry";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot carry"), std::string::npos) << e.what();
  }
}

TEST(WongReeceTerrain, ABrakedWheelStopsTheRunCleanlyWithItsLastGoodState) {
  WheelSimulation sim(wongReeceScene("lete_sand"), test_support::rigWheel());
  sim.advanceTo(1.0);
  sim.setCommand({1.0, 1.0});  // v > r w: slip < 0, outside the driven-wheel model
  RigState before;
  bool stopped = false;
  for (int i = 0; i < 3 && !stopped; ++i) {  // the command reaches the wheel on the next step
    before = sim.state();
    try {
      sim.step();
    } catch (const SimulationError& e) {
      stopped = true;
      EXPECT_NE(std::string(e.what()).find("driven-wheel model"), std::string::npos) << e.what();
    }
  }
  ASSERT_TRUE(stopped) << "a braked wheel was accepted";
  EXPECT_EQ(sim.state().step, before.step);
  EXPECT_EQ(sim.state().z_m, before.z_m);
}

TEST(WongReeceTerrain, TheHardStripEndsWhereTheSoilBegins) {
  const SceneConfig scene = wongReeceScene("lete_sand");
  WheelSimulation sim(scene, test_support::rigWheel());
  EXPECT_EQ(sim.terrain().surfaceHeight(0.0, 0.0), 0.0);  // strip
  EXPECT_EQ(sim.terrain().surfaceHeight(0.6, 0.0), 0.0);  // soil
  EXPECT_TRUE(std::isnan(sim.terrain().surfaceHeight(-2.0, 0.0)));
  std::vector<TerrainPoint> cloud;
  sim.terrain().samplePoints(cloud);
  EXPECT_GT(cloud.size(), 100u);
}
