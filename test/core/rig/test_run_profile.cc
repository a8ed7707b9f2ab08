// The run's cost profile (core/rig/run_profile.h): each step is counted once, to the stage the rig is
// in, and the particle-steps are the particles each step moved.
#include <gtest/gtest.h>

#include <sstream>

#include "../test_wheels.h"
#include "fedem_terramechanics/core/dem/dem_system.h"
#include "fedem_terramechanics/core/rig/run_profile.h"
#include "fedem_terramechanics/core/rig/wheel_simulation.h"

using namespace fedem_terramechanics::core;

namespace {
// The hard strip up to x = 0.5 m, the Wong-Reece soil after it; the wheel starts at x = 0.2 m.
SceneConfig stripIntoSoil() {
  SceneConfig scene;
  scene.terrain.model = "wong_reece";
  scene.terrain.wong_reece.soil = "lete_sand";
  scene.terrain.rigid.x_start_m = -1.0;
  scene.terrain.wong_reece.x_start_m = 0.5;
  scene.rig.initial_x_m = 0.2;
  scene.integrator.time_step_s = 1e-4;
  return scene;
}
}  // namespace

TEST(RunProfile, EachStepCountsOnceToTheStageTheRigIsIn) {
  WheelSimulation sim(stripIntoSoil(), test_support::rigWheel());
  const double r = sim.wheel().radius_m, v = 0.5;
  sim.setCommand({v / r, v});  // rolling without slip
  RunProfile profile;
  std::int64_t steps = 0;
  double driving_from = -1.0;
  while (sim.state().x_m < 0.5 + 2.0 * r) {
    const RunStage expected = sim.state().phase != RigPhase::kDriving ? RunStage::kStartUp
                              : sim.state().x_m < 0.5                 ? RunStage::kHardGround
                              : sim.state().x_m < 0.5 + r             ? RunStage::kEntering
                                                                      : RunStage::kSteady;
    ASSERT_EQ(runStageOf(sim), expected) << "x = " << sim.state().x_m;
    if (expected != RunStage::kStartUp && driving_from < 0.0) driving_from = sim.state().time_s;
    profile.step(sim);
    ++steps;
    ASSERT_LT(steps, 200000) << "the wheel does not get to the soil";
  }
  const StageCost total = profile.total();
  EXPECT_EQ(total.steps, steps);
  EXPECT_NEAR(total.sim_s, sim.state().time_s, 1e-9);
  EXPECT_NEAR(profile.stage(RunStage::kStartUp).sim_s, driving_from, 1e-9);
  // At v = 0.5 m/s: 0.3 m of strip, one radius entering, then steady travel.
  EXPECT_NEAR(profile.stage(RunStage::kHardGround).sim_s, 0.3 / v, 2e-3);
  EXPECT_NEAR(profile.stage(RunStage::kEntering).sim_s, r / v, 2e-3);
  EXPECT_GT(profile.stage(RunStage::kSteady).steps, 0);
  EXPECT_GT(total.wall_s, 0.0);
  EXPECT_EQ(total.terrain.particle_steps, 0.0);  // a continuum model moves no particles
  std::ostringstream csv;
  profile.writeCsv(csv, {{"run", total}});
  const std::string text = csv.str();
  for (const char* row : {"stage,sim_s,steps,wall_s", "\nstart_up,", "\nhard_ground,", "\nentering,",
                          "\nsteady,", "\ntotal,", "\nrun,"})
    EXPECT_NE(text.find(row), std::string::npos) << row << " missing from\n" << text;
}

TEST(RunProfile, ParticleStepsAreTheParticlesEachStepMoved) {
  DemConfig c;
  c.time_step_s = 5e-7;
  DemSystem dem(c);
  for (int i = 0; i < 10; ++i) dem.particles().add({0.02 * i, 0.0, 0.5}, 0.005, 2400);  // falling freely
  // Only the spheres with x < 0.05 m (the first three) move while the region is set.
  dem.setActiveRegion(Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(0.05, 1, 1)));
  for (int k = 0; k < 100; ++k) dem.step();
  EXPECT_EQ(dem.movedParticleSteps(), 300u);
  dem.clearActiveRegion();
  for (int k = 0; k < 50; ++k) dem.step();
  EXPECT_EQ(dem.movedParticleSteps(), 300u + 500u);
  EXPECT_GT(dem.timings().active_s, 0.0);
}
