// io::makeBed: a bed written with its description, and a diverging consolidation keeping its last
// good state beside the bed instead of losing the work.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/io/bed_maker.h"

using namespace fedem_terramechanics;

namespace {
io::BedJob tinyJob(const std::string& name) {
  io::BedJob job;
  job.generation.box_hi = Eigen::Vector3d(0.06, 0.05, 0.04);
  job.dem.particle_material = core::Material{1e8, 0.3, 2400};
  job.dem.particle_contact.friction = 0.5;
  job.dem.particle_contact.restitution = 0.3;
  job.dem.time_step_s = 1.5e-5;
  job.dem.domain_lo = Eigen::Vector3d::Constant(-0.05);
  job.dem.domain_hi = Eigen::Vector3d(0.11, 0.1, 0.09);
  job.consolidation.max_time_s = 0.3;
  job.out = ::testing::TempDir() + name;
  std::remove(job.out.c_str());
  std::remove((job.out + ".diverged").c_str());
  return job;
}
bool exists(const std::string& p) { return std::ifstream(p).good(); }
}  // namespace

TEST(BedMaker, WritesTheBedWithItsDescription) {
  const io::BedJob job = tinyJob("made.fedembed");
  const io::MadeBed made = io::makeBed(job);
  EXPECT_GT(made.spheres, 20u);
  EXPECT_TRUE(io::bedUpToDate(job.out, job.description()));
  io::BedJob other = job;
  other.dem.particle_contact.friction = 0.6;
  EXPECT_FALSE(io::bedUpToDate(job.out, other.description()));
}

TEST(BedMaker, ADivergingConsolidationKeepsItsLastGoodState) {
  io::BedJob job = tinyJob("diverges.fedembed");
  job.dem.time_step_s = 4e-4;  // far past the Hertz time: the energy or speed guard trips
  job.dem.allow_unstable_time_step = true;
  job.dem.guards.checkpoint_interval_steps = 5;
  try {
    io::makeBed(job);
    FAIL() << "the consolidation did not diverge";
  } catch (const core::SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("the last good state is in " + job.out + ".diverged"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(exists(job.out));
  EXPECT_TRUE(exists(job.out + ".diverged"));
}

// A scene's reductions are for its runs: its bed is made with every sphere moving and the engine's own
// skin, so that tuning them does not make another bed.
TEST(BedMaker, ASceneBedIsMadeWithoutTheRunsReductions) {
  core::SceneConfig scene;
  scene.terrain.model = "dem";
  scene.terrain.dem.bed_file = ::testing::TempDir() + "scene.fedembed";
  scene.terrain.dem.dem.sleep.enabled = true;
  scene.terrain.dem.dem.skin_m = 0.003;
  const io::BedJob job = io::bedJobFromScene(scene, "test");
  EXPECT_FALSE(job.dem.sleep.enabled);
  EXPECT_EQ(job.dem.skin_m, core::DemConfig{}.skin_m);
  core::SceneConfig plain = scene;
  plain.terrain.dem.dem.sleep.enabled = false;
  plain.terrain.dem.dem.skin_m = core::DemConfig{}.skin_m;
  EXPECT_EQ(io::bedJobFromScene(plain, "test").description(), job.description());
}
