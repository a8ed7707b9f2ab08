// The wheel on a DEM sand bed: lowered gently, it comes to rest with the sand carrying its load.
#include <gtest/gtest.h>

#include "../test_wheels.h"
#include "fedem_terramechanics/core/bed/bed_generation.h"
#include "fedem_terramechanics/core/bed/consolidation.h"
#include "fedem_terramechanics/core/rig/state_file.h"
#include "fedem_terramechanics/core/rig/wheel_simulation.h"
#include "fedem_terramechanics/core/terrain/dem_terrain.h"

using namespace fedem_terramechanics::core;

namespace {
// A small bin of frictional sand with rolling resistance, generated and consolidated once.
struct SandBin {
  DemTerrainConfig terrain;
  std::string bed;
  SandBin() {
    terrain.bin_lo = Eigen::Vector3d(-0.15, -0.1, -0.06);
    terrain.bin_hi = Eigen::Vector3d(0.15, 0.1, 0.0);
    DemConfig& d = terrain.dem;
    d.particle_material = Material{1e8, 0.3, 2400};
    d.particle_contact.friction = 0.5;
    d.particle_contact.rolling_friction = 0.1;
    d.particle_contact.restitution = 0.3;
    d.time_step_s = 1e-5;
    d.domain_lo = terrain.bin_lo - Eigen::Vector3d::Constant(0.2);
    d.domain_hi = terrain.bin_hi + Eigen::Vector3d::Constant(0.4);
    BedGenerationConfig g;
    g.box_lo = terrain.bin_lo;
    g.box_hi = terrain.bin_hi;
    const GeneratedBed b = generateHierarchicalBed(g);
    DemSystem dem(d);
    dem.addSurface(
        std::make_shared<MeshSurface>("bin", makeOpenBoxMesh(terrain.bin_lo, terrain.bin_hi, 8), 1),
        terrain.bin_material, terrain.bin_contact);
    for (const auto& s : b.spheres) dem.particles().add(s.position_m, s.radius_m, 2400);
    ConsolidationConfig cc;
    cc.max_time_s = 0.6;
    consolidate(dem, cc);
    bed = ::testing::TempDir() + "dem_terrain_bed.fedembed";
    saveBed(bed, dem,
            describeBed(d, terrain.bin_lo, terrain.bin_hi, {{"generation.method", "hierarchical"}}));
    terrain.bed_file = bed;
  }
};

const SandBin& sandBin() {
  static const SandBin bin;
  return bin;
}

WheelGeometry wheel() { return test_support::rigWheel(); }
}  // namespace

TEST(DemTerrain, TheWheelComesToRestWithTheSandCarryingItsLoad) {
  const SandBin& bin = sandBin();
  SceneConfig scene;
  scene.terrain.model = "rigid";  // a label here: the terrain is built below
  scene.rig.vertical_load_n = 60.0;
  scene.rig.initial_clearance_m = 0.002;
  scene.rig.load_ramp_time_s = 0.1;
  scene.rig.settle_time_s = 0.15;
  scene.integrator.time_step_s = 1e-5;
  scene.terrain.rigid.x_start_m = -0.6;  // the hard strip lies before the bin
  scene.terrain.rigid.length_m = 0.45;
  const double mass = scene.rig.vertical_load_n / 9.81;
  auto terrain = std::make_unique<DemTerrain>(bin.terrain, scene.terrain.rigid,
                                              std::vector<TerrainBody>{{wheel(), mass}}, scene.wheel);
  const double datum = terrain->bedSurfaceHeight();
  EXPECT_GT(datum, -0.03);
  EXPECT_LT(datum, 0.0);
  EXPECT_EQ(terrain->surfaceHeight(0.0, 0.0), datum);
  EXPECT_EQ(terrain->surfaceHeight(-0.5, 0.0), datum);  // over the strip, levelled with the sand
  {
    DemTerrainConfig unlevelled = bin.terrain;
    unlevelled.level_strip_with_bed = false;
    const DemTerrain t(unlevelled, scene.terrain.rigid, {{wheel(), mass}}, scene.wheel);
    EXPECT_EQ(t.surfaceHeight(-0.5, 0.0), scene.terrain.rigid.surface_z_m);
  }
  EXPECT_TRUE(std::isnan(terrain->surfaceHeight(1.0, 0.0)));
  WheelSimulation sim(scene, wheel(), std::move(terrain));
  double p_max = 0;
  while (sim.state().phase != RigPhase::kDriving) {
    sim.step();
    p_max = std::max(p_max, sim.report().normal_force_n);
  }
  double p = 0;
  const int n = 5000;  // 0.05 s
  for (int i = 0; i < n; ++i) {
    sim.step();
    p += sim.report().normal_force_n / n;
  }
  EXPECT_NEAR(p, 60.0, 0.1 * 60.0);
  EXPECT_GT(sim.report().sinkage_m, 0.0);
  EXPECT_LT(sim.report().sinkage_m, 0.03);
  EXPECT_GT(sim.report().contacts, 10);
  EXPECT_LT(p_max, 2.0 * 60.0);  // lowered, not dropped
}

namespace {
// The wheel driving into the sand bin at 30 % slip, with sleeping and an active region on: every
// kind of state the DEM terrain keeps is in play.
struct DrivenRun {
  SceneConfig scene;
  DemTerrainConfig terrain = sandBin().terrain;
  DrivenRun() {
    scene.terrain.model = "rigid";  // a label here: the terrain is built in make()
    scene.rig.vertical_load_n = 60.0;
    scene.rig.initial_x_m = 0.0;
    scene.rig.initial_clearance_m = 0.001;
    scene.rig.load_ramp_time_s = 0.01;
    scene.rig.settle_time_s = 0.01;
    scene.integrator.time_step_s = 1e-5;
    scene.terrain.rigid.x_start_m = -0.6;
    scene.terrain.rigid.length_m = 0.45;
    terrain.dem.sleep.enabled = true;
    terrain.dem.sleep.rest_steps = 100;
    terrain.dem.sleep.wake_distance_m = 0.0;    // the sand beside the wheel sleeps
    terrain.active_region = {true, 0.12, 0.3};  // the sand at the back wall is frozen
  }
  std::unique_ptr<WheelSimulation> make() const {
    const double mass = scene.rig.vertical_load_n / 9.81;
    return std::make_unique<WheelSimulation>(
        scene, wheel(),
        std::make_unique<DemTerrain>(terrain, scene.terrain.rigid, std::vector<TerrainBody>{{wheel(), mass}},
                                     scene.wheel));
  }
};

void expectSameRun(const WheelSimulation& a, const WheelSimulation& b) {
  EXPECT_EQ(a.state().step, b.state().step);
  EXPECT_EQ(a.state().x_m, b.state().x_m);
  EXPECT_EQ(a.state().z_m, b.state().z_m);
  EXPECT_EQ(a.state().vz_m_s, b.state().vz_m_s);
  EXPECT_EQ(a.report().force_n, b.report().force_n);
  EXPECT_EQ(a.report().torque_nm, b.report().torque_nm);
  EXPECT_EQ(a.report().sinkage_m, b.report().sinkage_m);
  const auto& pa = static_cast<const DemTerrain&>(a.terrain()).dem().particles();
  const auto& pb = static_cast<const DemTerrain&>(b.terrain()).dem().particles();
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) {
    ASSERT_EQ(pa.position[i], pb.position[i]) << i;
    ASSERT_EQ(pa.angular_velocity[i], pb.angular_velocity[i]) << i;
  }
  EXPECT_EQ(a.terrain().sleepingParticles(), b.terrain().sleepingParticles());
  // and everything else a state file holds (the energy guard's budget, the counters, the springs)
  EXPECT_TRUE(simulationPayload(a, "") == simulationPayload(b, ""));
}
}  // namespace

// A state file holds the whole run (the rig and its report, the strip's springs, the sand with its
// springs, sleep counters and removed count): the run restored from it goes on bit for bit.
TEST(DemTerrain, ARunRestoredFromItsStateFileGoesOnBitForBit) {
  const DrivenRun run;
  auto a = run.make();
  // (With no wake distance the wheel still wakes the sleeping sand it reaches: the moving box is grown
  // by a sphere's radius. Without that it went through the sand and stopped the run.)
  while (a->state().phase != RigPhase::kDriving) a->step();
  a->setCommand({3.0, 0.7 * 3.0 * wheel().radius_m});
  for (int k = 0; k < 1500; ++k) a->step();
  ASSERT_GT(a->terrain().sleepingParticles(), 0u);
  ASSERT_GT(a->report().contacts, 0);
  const std::string path = ::testing::TempDir() + "dem_run_state.bin";
  saveSimulationState(path, *a, "run");
  auto b = run.make();
  loadSimulationState(path, *b, "run");
  EXPECT_EQ(b->report().force_n, a->report().force_n);  // it publishes what the run published
  for (int k = 0; k < 1500; ++k) {
    a->step();
    b->step();
  }
  expectSameRun(*a, *b);
}

// A file that fails half-way (the sand's part cut short) leaves the simulation as it was.
TEST(DemTerrain, ARestoreThatFailsLeavesTheRunAsItWas) {
  const DrivenRun run;
  auto a = run.make();
  for (int k = 0; k < 300; ++k) a->step();
  const std::string path = ::testing::TempDir() + "dem_run_cut.bin";
  saveSimulationState(path, *a, "run");
  std::vector<char> payload = readStateFile(path);
  payload.resize(payload.size() - 1000);
  writeStateFile(path, payload);
  auto b = run.make(), twin = run.make();
  for (int k = 0; k < 200; ++k) {
    b->step();
    twin->step();
  }
  try {
    loadSimulationState(path, *b, "run");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("state file '" + path + "': "), std::string::npos) << e.what();
  }
  for (int k = 0; k < 200; ++k) {
    b->step();
    twin->step();
  }
  expectSameRun(*b, *twin);
}

TEST(DemTerrain, ABedMadeForAnotherSandIsRefused) {
  SandBin bin = sandBin();
  bin.terrain.dem.particle_contact.friction = 0.3;
  SceneConfig scene;
  try {
    DemTerrain t(bin.terrain, scene.terrain.rigid, {{wheel(), 100.0}}, scene.wheel);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("sand_sand.friction: file 0.5, scene 0.29999999999999999"),
              std::string::npos)
        << e.what();
  }
}

TEST(DemTerrain, CoarseGrainingScalesTheSpheresAndTheRateDampingAndNeedsItsOwnBed) {
  SandBin bin = sandBin();
  DemTerrainConfig coarse = bin.terrain;
  coarse.coarse_grain = 2.0;
  coarse.dem.particle_contact.damping_model = DampingModel::kMassProportionalRate;
  coarse.dem.particle_contact.normal_damping_rate_per_s = 50.0;
  coarse.dem.particle_contact.tangential_damping_rate_per_s = 45.0;
  EXPECT_DOUBLE_EQ(coarse.generationInBin().radius_min_m, 2.0 * bin.terrain.generationInBin().radius_min_m);
  EXPECT_DOUBLE_EQ(coarse.generationInBin().radius_max_m, 2.0 * bin.terrain.generationInBin().radius_max_m);
  EXPECT_DOUBLE_EQ(coarse.demConfig().particle_contact.normal_damping_rate_per_s, 25.0);
  EXPECT_DOUBLE_EQ(coarse.demConfig().particle_contact.tangential_damping_rate_per_s, 22.5);
  EXPECT_DOUBLE_EQ(coarse.wheelContact().normal_damping_rate_per_s,
                   0.5 * bin.terrain.wheel_contact.normal_damping_rate_per_s);
  EXPECT_DOUBLE_EQ(coarse.binContact().tangential_damping_rate_per_s,
                   0.5 * bin.terrain.bin_contact.tangential_damping_rate_per_s);
  // The fine bed does not serve the coarse scene (its spheres are half the size), and says why.
  coarse.dem.particle_contact = bin.terrain.dem.particle_contact;
  try {
    loadBedFor(coarse);
    FAIL() << "a bed of fine spheres served a coarse-grained scene";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("the scene's sand is 10 to 14 mm"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("coarse_grain 2"), std::string::npos) << e.what();
  }
  // A bed of the coarse spheres serves it, and not the fine scene.
  DemSystem dem(coarse.demConfig());
  const GeneratedBed b = generateHierarchicalBed(coarse.generationInBin());
  for (const auto& sp : b.spheres) dem.particles().add(sp.position_m, sp.radius_m, 2400);
  coarse.bed_file = ::testing::TempDir() + "dem_terrain_coarse_bed.fedembed";
  saveBed(coarse.bed_file, dem, describeBed(coarse.demConfig(), coarse.bin_lo, coarse.bin_hi));
  EXPECT_EQ(loadBedFor(coarse).particles.size(), b.spheres.size());
  DemTerrainConfig fine = bin.terrain;
  fine.bed_file = coarse.bed_file;
  EXPECT_THROW(loadBedFor(fine), ConfigError);
  // Out of range is refused by name.
  coarse.coarse_grain = 0.5;
  ValidationReport r;
  coarse.validate("terrain.dem", r);
  std::string all;
  for (const auto& p : r.problems()) all += p + "\n";
  EXPECT_NE(all.find("terrain.dem.coarse_grain"), std::string::npos) << all;
}

TEST(DemTerrain, TheFactoryBuildsItByNameAndItsSettingsAreValidated) {
  const SandBin& bin = sandBin();
  SceneConfig scene;
  scene.terrain.model = "dem";
  scene.terrain.dem = bin.terrain;
  scene.integrator.time_step_s = 1e-5;
  scene.rig.vertical_load_n = 60.0;
  scene.terrain.rigid.x_start_m = -0.6;
  scene.terrain.rigid.length_m = 0.45;
  WheelSimulation sim(scene, wheel());
  EXPECT_EQ(sim.terrain().modelName(), "dem");
  for (int i = 0; i < 200; ++i) sim.step();
  std::vector<TerrainPoint> cloud;
  sim.terrain().samplePoints(cloud);
  EXPECT_GT(cloud.size(), 500u);
  // The DEM's own limit applies: a step above it is refused with the figures.
  scene.integrator.time_step_s = 1e-3;
  try {
    WheelSimulation too_big(scene, wheel());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("exceeds the stability limit of the 'dem' terrain"),
              std::string::npos)
        << e.what();
  }
  scene.terrain.dem.bed_file.clear();
  try {
    scene.validate();
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("terrain.dem.bed_file"), std::string::npos) << e.what();
  }
}

namespace {
// A small wheel (r = 5 cm, 4 cm wide) rolling at 5 cm/s and slip 0.3 along +x turned by `yaw` about
// z, and sinking at `sink` m/s, its centre at (x, y, z) at t = 0 and at time t.
struct SmallWheel {
  double x, y, z, sink, yaw = 0.0;
  WheelKinematics at(double t) const {
    const double r = 0.05, v = 0.05;
    const Eigen::AngleAxisd turn(yaw, Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d ahead = turn * Eigen::Vector3d::UnitX();
    WheelKinematics k;
    k.pose = Eigen::Translation3d(Eigen::Vector3d(x, y, z - sink * t) + v * t * ahead) * turn *
             Eigen::AngleAxisd(v * t / (0.7 * r), Eigen::Vector3d::UnitY());
    k.linear_velocity = v * ahead - Eigen::Vector3d(0.0, 0.0, sink);
    k.angular_velocity = turn * Eigen::Vector3d(0.0, v / (0.7 * r), 0.0);
    return k;
  }
};

// Just touching the highest grain under it at (x, y).
SmallWheel touching(const DemTerrain& t, double x, double y, double sink) {
  return {x, y, t.highestPointUnder(x, y, 0.05, 0.02) + 0.05, sink};
}

TerrainBody smallWheel(const std::string& link) {
  TerrainBody b;
  b.wheel.link_name = link;
  b.wheel.radius_m = 0.05;
  b.wheel.width_m = 0.04;
  b.wheel.mass_kg = 1.0;
  b.wheel.mesh = makeCylinderMesh(0.05, 0.04, 48, 2);
  b.vertical_mass_kg = 3.0;
  return b;
}

// A scene whose hard strip lies before the bin.
SceneConfig stripBeforeTheBin() {
  SceneConfig scene;
  scene.terrain.rigid.x_start_m = -0.6;
  scene.terrain.rigid.length_m = 0.45;
  return scene;
}

// The bin's sand with the region (2 cm behind, 3 cm ahead of each wheel) and sleeping on.
DemTerrainConfig reducedSand() {
  DemTerrainConfig c = sandBin().terrain;
  c.active_region = {true, 0.02, 0.03};
  c.dem.sleep.enabled = true;
  c.dem.sleep.rest_steps = 50;
  return c;
}
}  // namespace

TEST(DemTerrain, ASecondWheelOutOfTheSandLeavesTheFirstsRunBitForBit) {
  // One wheel alone, and the same wheel beside a second one held 10 cm above the sand at the same x
  // (its region the same, its wake zone holding no grain): the same forces and sand at every step.
  const SceneConfig scene = stripBeforeTheBin();
  const DemTerrainConfig sand = reducedSand();
  DemTerrain alone(sand, scene.terrain.rigid, {smallWheel("a")}, scene.wheel);
  DemTerrain pair(sand, scene.terrain.rigid, {smallWheel("a"), smallWheel("b")}, scene.wheel);
  const SmallWheel a = touching(alone, -0.08, 0.0, 0.1);
  const SmallWheel b{a.x, 0.05, a.z + 0.1, 0.0};
  std::vector<TerrainForces> f;
  double most_fz = 0.0;
  for (int k = 0; k < 300; ++k) {
    const TerrainForces one = alone.step(a.at(1e-4 * k), 1e-4);
    pair.step({a.at(1e-4 * k), b.at(1e-4 * k)}, 1e-4, f);
    ASSERT_EQ(f[0].force_n, one.force_n) << "step " << k;
    ASSERT_EQ(f[0].torque_nm, one.torque_nm) << "step " << k;
    ASSERT_EQ(f[0].contacts, one.contacts) << "step " << k;
    ASSERT_EQ(f[1].contacts, 0);
    ASSERT_EQ(f[1].force_n, Eigen::Vector3d::Zero());
    most_fz = std::max(most_fz, one.force_n.z());
  }
  EXPECT_GT(most_fz, 1.0);  // it went 3 mm below the highest grain
  EXPECT_EQ(pair.movingParticles(), alone.movingParticles());
  const Particles &pa = alone.dem().particles(), &pb = pair.dem().particles();
  for (std::size_t i = 0; i < pa.size(); ++i) ASSERT_EQ(pa.position[i], pb.position[i]) << i;
}

TEST(DemTerrain, TwoWheelsInOneBedEachFeelTheirSandAndTheRegionIsTheUnionOfTheirs) {
  const SceneConfig scene = stripBeforeTheBin();
  DemTerrainConfig sand = reducedSand();
  sand.dem.sleep.enabled = false;  // (the moving sand is then exactly the region's)
  DemTerrain front(sand, scene.terrain.rigid, {smallWheel("front")}, scene.wheel);
  DemTerrain back(sand, scene.terrain.rigid, {smallWheel("back")}, scene.wheel);
  DemTerrain both(sand, scene.terrain.rigid, {smallWheel("front"), smallWheel("back")}, scene.wheel);
  // The back wheel sinks twice as fast, rolling along +y.
  const SmallWheel f0 = touching(both, 0.07, -0.04, 0.1);
  SmallWheel b0 = touching(both, -0.07, 0.04, 0.2);
  b0.yaw = 0.5 * M_PI;
  std::vector<TerrainForces> f;
  both.step({f0.at(0.0), b0.at(0.0)}, 1e-4, f);
  front.step(f0.at(0.0), 1e-4);
  back.step(b0.at(0.0), 1e-4);
  // The regions [x - 2 cm, x + 3 cm] around x = -0.07 and 0.07 are apart: the sand moving is theirs.
  EXPECT_EQ(both.movingParticles(), front.movingParticles() + back.movingParticles());
  EXPECT_GT(front.movingParticles(), 50u);
  EXPECT_LT(both.movingParticles(), both.particleCount() / 2);
  // Over the last 10 ms of 40 (the front 4 mm into the sand, the back 8), the mean vertical forces.
  Eigen::Vector2d mean_fz = Eigen::Vector2d::Zero();
  for (int k = 1; k < 400; ++k) {
    both.step({f0.at(1e-4 * k), b0.at(1e-4 * k)}, 1e-4, f);
    if (k >= 300) mean_fz += 0.01 * Eigen::Vector2d(f[0].force_n.z(), f[1].force_n.z());
    // G and R sum the contact forces along each wheel's heading: +x for the front, +y for the back.
    ASSERT_NEAR(f[0].gross_traction_n + f[0].resistance_n, f[0].force_n.x(),
                1e-9 + 1e-9 * f[0].force_n.norm());
    ASSERT_NEAR(f[1].gross_traction_n + f[1].resistance_n, f[1].force_n.y(),
                1e-9 + 1e-9 * f[1].force_n.norm());
  }
  EXPECT_GT(f[1].gross_traction_n - f[1].resistance_n, 0.1);  // (the back wheel's sums are not both 0)
  // Each wheel's sinkage below the bed's datum, where it is at the last step's start.
  for (std::size_t k = 0; k < 2; ++k) {
    const WheelKinematics w = (k == 0 ? f0 : b0).at(1e-4 * 399);
    EXPECT_NEAR(f[k].sinkage_m, both.bedSurfaceHeight() - (w.pose.translation().z() - 0.05), 1e-15) << k;
  }
  EXPECT_GT(f[1].sinkage_m, f[0].sinkage_m);
  EXPECT_GT(mean_fz[0], 1.0);
  EXPECT_GT(mean_fz[1], 1.2 * mean_fz[0]);           // deeper
  EXPECT_THROW(both.step(f0.at(0.0), 1e-4), Error);  // two bodies, one kinematics
}
