// The rig on hard terrain: force balance at rest, traction up to the friction limit, guards.
#include <gtest/gtest.h>

#include "../test_wheels.h"
#include "fedem_terramechanics/core/rig/wheel_metrics.h"
#include "fedem_terramechanics/core/rig/wheel_simulation.h"

using namespace fedem_terramechanics::core;

namespace {
WheelGeometry seedWheel() { return test_support::rigWheel(); }

void settle(WheelSimulation& sim) {
  sim.advanceTo(1.0);
  ASSERT_EQ(sim.state().phase, RigPhase::kDriving);
}

double meanOver(WheelSimulation& sim, double duration, double WheelReport::*field) {
  const int n = int(std::round(duration / sim.timeStep()));
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    sim.step();
    sum += sim.report().*field;
  }
  return sum / n;
}
}  // namespace

TEST(WheelMetrics, SlipConventions) {
  EXPECT_DOUBLE_EQ(slipRatio(0.16, 5.0, 0.8 * 0.16 * 5.0), 0.2);          // driven: 1 - v / (r w)
  EXPECT_DOUBLE_EQ(slipRatio(0.16, 5.0, 0.0), 1.0);                       // spinning in place
  EXPECT_NEAR(slipRatio(0.16, 5.0, 1.0), 0.16 * 5.0 / 1.0 - 1.0, 1e-15);  // braking: r w / v - 1
  EXPECT_DOUBLE_EQ(slipRatio(0.16, 0.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(linearVelocityForSlip(0.16, 5.0, 0.3), 0.7 * 0.8);
}

TEST(WheelSimulation, AtRestTheNormalForceEqualsTheLoad) {
  WheelSimulation sim(SceneConfig{}, seedWheel());
  settle(sim);
  const double p = meanOver(sim, 0.2, &WheelReport::normal_force_n);
  EXPECT_NEAR(p, 1295.0, 0.01 * 1295.0);
  EXPECT_NEAR(sim.report().normal_force_n, 1295.0, 0.01 * 1295.0);  // steady, not just on average
  EXPECT_GT(sim.report().sinkage_m, 0.0);  // the soft wheel flattens: the rim dips below the surface
  EXPECT_LT(sim.report().sinkage_m, 0.01);
  EXPECT_EQ(sim.report().contacts, 5);
}

TEST(WheelSimulation, LoweringIsGentle) {
  WheelSimulation sim(SceneConfig{}, seedWheel());
  double p_max = 0;
  while (sim.state().time_s < 1.0) {
    sim.step();
    p_max = std::max(p_max, sim.report().normal_force_n);
  }
  EXPECT_LT(p_max, 1.1 * 1295.0);  // no drop: the load never overshoots by more than 10 %
}

TEST(WheelSimulation, TractionReachesTheFrictionLimitAtPositiveSlip) {
  WheelSimulation sim(SceneConfig{}, seedWheel());
  settle(sim);
  const double w = 5.0, s = 0.3;
  sim.setCommand({w, linearVelocityForSlip(0.16, w, s)});
  sim.advanceTo(sim.state().time_s + 0.2);
  EXPECT_NEAR(sim.report().slip, s, 1e-12);
  const double dp = meanOver(sim, 0.2, &WheelReport::drawbar_pull_n);
  const double p = sim.report().normal_force_n;
  EXPECT_NEAR(dp, 0.3 * 1295.0, 0.02 * 0.3 * 1295.0);  // mu P: the whole friction cone is used
  EXPECT_NEAR(p, 1295.0, 0.02 * 1295.0);
  // The motor balances the traction's moment about the axle: T ~ N (r - sinkage).
  EXPECT_NEAR(sim.report().driving_torque_nm, dp * (0.16 - sim.report().sinkage_m), 0.05 * dp * 0.16);
  EXPECT_GT(sim.report().gross_traction_n, 0.0);
}

TEST(WheelSimulation, FreeModeAcceleratesUnderTractionMinusTowingLoad) {
  SceneConfig scene;
  scene.rig.mode = RigMode::kFree;
  scene.rig.towing_load_n = 100.0;
  WheelSimulation sim(scene, seedWheel());
  settle(sim);
  sim.setCommand({5.0, 0.0});
  sim.advanceTo(sim.state().time_s + 0.3);
  EXPECT_GT(sim.report().v_m_s, 0.0);
  EXPECT_GT(sim.report().slip, 0.0);
  EXPECT_LT(sim.report().slip, 1.0);
}

TEST(WheelSimulation, CommandsWaitUntilTheWheelHasSettled) {
  WheelSimulation sim(SceneConfig{}, seedWheel());
  sim.setCommand({5.0, 0.5});
  sim.advanceTo(0.3);
  EXPECT_NE(sim.state().phase, RigPhase::kDriving);
  EXPECT_EQ(sim.state().vx_m_s, 0.0);
}

TEST(WheelSimulation, BadCommandsAreRefusedAndTheLastGoodOneHolds) {
  WheelSimulation sim(SceneConfig{}, seedWheel());
  sim.setCommand({2.0, 0.1});
  EXPECT_THROW(sim.setCommand({std::nan(""), 0.1}), Error);
  EXPECT_THROW(sim.setCommand({2.0, INFINITY}), Error);
  EXPECT_THROW(sim.setCommand({1e6, 0.1}), Error);
  EXPECT_EQ(sim.state().command.angular_velocity_rad_s, 2.0);
  EXPECT_EQ(sim.state().command.linear_velocity_m_s, 0.1);
}

TEST(WheelSimulation, TimeStepBeyondTheStabilityLimitIsRefusedWithBothFigures) {
  SceneConfig scene;
  scene.integrator.time_step_s = 0.05;
  try {
    WheelSimulation sim(scene, seedWheel());
    FAIL() << "accepted an unstable step";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("integrator.time_step_s = 0.05"), std::string::npos) << m;
    EXPECT_NE(m.find("largest allowed step"), std::string::npos) << m;
  }
  scene.integrator.allow_unstable_time_step = true;
  EXPECT_NO_THROW(WheelSimulation(scene, seedWheel()));
}

TEST(WheelSimulation, OverlapGuardStopsTheRunAndKeepsTheLastGoodState) {
  SceneConfig scene;
  scene.rig.vertical_load_n = 2e6;  // far more than the soft wheel can carry
  scene.integrator.time_step_s = 1e-5;
  scene.integrator.allow_unstable_time_step = true;
  WheelSimulation sim(scene, seedWheel());
  bool stopped = false;
  RigState before;
  for (int i = 0; i < 2000000 && !stopped; ++i) {
    before = sim.state();
    try {
      sim.step();
    } catch (const SimulationError& e) {
      stopped = true;
      EXPECT_NE(std::string(e.what()).find("guards.max_overlap_fraction"), std::string::npos) << e.what();
    }
  }
  ASSERT_TRUE(stopped);
  EXPECT_EQ(sim.state().step, before.step);
  EXPECT_EQ(sim.state().z_m, before.z_m);
  EXPECT_TRUE(std::isfinite(sim.state().z_m));
}

TEST(WheelSimulation, DrivingOffTheStripStopsCleanly) {
  SceneConfig scene;
  scene.terrain.rigid.length_m = 1.1;  // ends at x = 0.6
  WheelSimulation sim(scene, seedWheel());
  settle(sim);
  sim.setCommand({5.0, 0.8});
  EXPECT_THROW(sim.advanceTo(sim.state().time_s + 2.0), SimulationError);
  EXPECT_LE(sim.state().x_m, 0.6);
}

TEST(WheelSimulation, IdenticalRunsAreBitIdentical) {
  auto run = [] {
    WheelSimulation sim(SceneConfig{}, seedWheel());
    settle(sim);
    sim.setCommand({5.0, 0.56});
    sim.advanceTo(1.3);
    return sim.report();
  };
  const WheelReport a = run(), b = run();
  EXPECT_EQ(a.drawbar_pull_n, b.drawbar_pull_n);
  EXPECT_EQ(a.normal_force_n, b.normal_force_n);
  EXPECT_EQ(a.position_m, b.position_m);
}

TEST(WheelSimulation, InALaneOffTheMiddleTheRigAnswersAsInTheMiddle) {
  // rig.lane_y_m moves the track sideways: on the uniform strip the same pass gives the same forces
  // (to the strip's triangles, which lie otherwise under it), its report where the wheel is.
  const auto pass = [](double lane) {
    SceneConfig scene;
    scene.rig.lane_y_m = lane;
    WheelSimulation sim(scene, seedWheel());
    settle(sim);
    sim.setCommand({5.0, linearVelocityForSlip(0.16, 5.0, 0.2)});
    sim.advanceTo(sim.state().time_s + 0.2);
    EXPECT_EQ(sim.kinematics().pose.translation().y(), lane);  // where the terrain sees it
    return sim.report();
  };
  const WheelReport middle = pass(0.0), lane = pass(0.1);
  EXPECT_EQ(middle.position_m.y(), 0.0);
  EXPECT_EQ(lane.position_m.y(), 0.1);
  EXPECT_NEAR(lane.normal_force_n, middle.normal_force_n, 1e-6 * middle.normal_force_n);
  EXPECT_NEAR(lane.drawbar_pull_n, middle.drawbar_pull_n, 1e-6 * middle.normal_force_n);
  EXPECT_NEAR(lane.sinkage_m, middle.sinkage_m, 1e-9);
  EXPECT_NEAR(lane.force_n.y(), 0.0, 1e-6 * middle.normal_force_n);
  SceneConfig off;
  off.rig.lane_y_m = 5.0;  // past the strip's side
  EXPECT_THROW(WheelSimulation(off, seedWheel()), ConfigError);
}
