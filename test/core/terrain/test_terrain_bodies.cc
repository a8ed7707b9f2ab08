// Several bodies in one terrain: each answers for itself, as it would alone; the one-body terrain is the
// case of one.
#include <gtest/gtest.h>

#include "../test_wheels.h"
#include "fedem_terramechanics/core/terrain/terrain_factory.h"
#include "fedem_terramechanics/core/terrain/wong_reece_terrain.h"

using namespace fedem_terramechanics::core;

namespace {
constexpr double kMass = 25.0;  // each wheel's share of the vehicle [kg]

SceneConfig scene(const std::string& model) {
  SceneConfig s;
  s.terrain.model = model;
  s.terrain.rigid.x_start_m = -1.0;  // a strip up to the soil at x = 0.5 (wong_reece)
  s.terrain.rigid.length_m = 3.0;
  s.terrain.rigid.width_m = 1.0;
  s.terrain.wong_reece.soil = "lete_sand";
  s.terrain.wong_reece.x_start_m = 0.5;
  s.terrain.wong_reece.width_m = 1.0;
  return s;
}

// A wheel at (x, y), its centre `depth` below the radius above the surface, driven at slip 0.2 along
// `heading` (radians about z from +x).
WheelKinematics rolling(double x, double y, double depth, double heading = 0.0) {
  const double r = test_support::rigWheel().radius_m, v = 0.2;
  WheelKinematics k;
  const Eigen::AngleAxisd turn(heading, Eigen::Vector3d::UnitZ());
  k.pose = Eigen::Translation3d(x, y, r - depth) * turn * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY());
  k.linear_velocity = turn * Eigen::Vector3d(v, 0.0, 0.0);
  k.angular_velocity = turn * Eigen::Vector3d(0.0, v / (0.8 * r), 0.0);
  return k;
}

std::vector<TerrainBody> wheels(int n) {
  return std::vector<TerrainBody>(std::size_t(n), TerrainBody{test_support::rigWheel(), kMass, 0.0});
}

void expectSame(const TerrainForces& a, const TerrainForces& b, const std::string& what) {
  EXPECT_EQ(a.force_n, b.force_n) << what;
  EXPECT_EQ(a.torque_nm, b.torque_nm) << what;
  EXPECT_EQ(a.gross_traction_n, b.gross_traction_n) << what;
  EXPECT_EQ(a.resistance_n, b.resistance_n) << what;
  EXPECT_EQ(a.contacts, b.contacts) << what;
}

// Two wheels side by side (y = -0.25 and 0.25), the second pressed deeper, stepped together for `steps`,
// against each alone in a terrain of its own: the same forces, bit for bit, at every step.
void expectEachAsAlone(const std::string& model, double x, int steps) {
  const SceneConfig s = scene(model);
  auto both = makeTerrain(s, wheels(2)), left = makeTerrain(s, wheels(1)), right = makeTerrain(s, wheels(1));
  ASSERT_EQ(both->bodyCount(), 2u);
  std::vector<TerrainForces> f;
  for (int k = 0; k < steps; ++k) {
    const std::vector<WheelKinematics> kin{rolling(x + 1e-4 * k, -0.25, 0.003),
                                           rolling(x + 1e-4 * k, 0.25, 0.006)};
    both->step(kin, 1e-4, f);
    ASSERT_EQ(f.size(), 2u);
    expectSame(f[0], left->step(kin[0], 1e-4), model + " left, step " + std::to_string(k));
    expectSame(f[1], right->step(kin[1], 1e-4), model + " right, step " + std::to_string(k));
    ASSERT_GT(f[0].force_n.z(), 0.0);
    ASSERT_GT(f[1].force_n.z(), f[0].force_n.z());  // deeper
    ASSERT_NEAR(f[0].sinkage_m, 0.003, 1e-12);      // below the surface at z = 0
    ASSERT_NEAR(f[1].sinkage_m, 0.006, 1e-12);
  }
}
}  // namespace

TEST(TerrainBodies, OnRigidGroundEachWheelOfSeveralIsAnsweredAsItWouldBeAlone) {
  expectEachAsAlone("rigid", 0.0, 50);
}

TEST(TerrainBodies, OnWongReeceSoilEachWheelOfSeveralIsAnsweredAsItWouldBeAlone) {
  expectEachAsAlone("wong_reece", 1.0, 50);
  expectEachAsAlone("wong_reece", 0.2, 5);  // on the strip before the soil
}

TEST(TerrainBodies, AStepWithTheWrongNumberOfBodiesIsRefusedByName) {
  for (const std::string model : {"rigid", "wong_reece"}) {
    auto t = makeTerrain(scene(model), wheels(2));
    std::vector<TerrainForces> f;
    try {
      t->step({rolling(0.0, 0.0, 0.001)}, 1e-4, f);
      FAIL() << model;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("'" + model + "' terrain carries 2 bodies; given 1 kinematics"),
                std::string::npos)
          << e.what();
    }
    EXPECT_THROW(t->step(rolling(0.0, 0.0, 0.001), 1e-4), Error);  // the one-body step
    EXPECT_THROW(t->stableTimeStep({100.0}), Error);
  }
  EXPECT_THROW(makeTerrain(scene("rigid"), std::vector<TerrainBody>{}), Error);
  EXPECT_THROW(makeTerrain(scene("rigid"), {{test_support::rigWheel(), 0.0, 0.0}}), Error);  // no mass
}

TEST(TerrainBodies, TheStableStepOfSeveralIsTheSmallestOfTheirs) {
  for (const std::string model : {"rigid", "wong_reece"}) {
    const SceneConfig s = scene(model);
    const double light = makeTerrain(s, wheels(1))->stableTimeStep({50.0}),
                 heavy = makeTerrain(s, wheels(1))->stableTimeStep({400.0});
    EXPECT_NE(light, heavy) << model;
    EXPECT_EQ(makeTerrain(s, wheels(2))->stableTimeStep({50.0, 400.0}), std::min(light, heavy)) << model;
  }
}

TEST(TerrainBodies, AWongReeceWheelDrivesAlongItsOwnHeading) {
  // The same wheel driving along +x and along +y (turned 90 degrees about z): the same soil answer,
  // turned with it (drawbar pull along the heading, the torque about the axle).
  const SceneConfig s = scene("wong_reece");
  auto along_x = makeTerrain(s, wheels(1)), along_y = makeTerrain(s, wheels(1));
  const TerrainForces a = along_x->step(rolling(1.0, 0.0, 0.01), 1e-4);
  const TerrainForces b = along_y->step(rolling(1.0, 0.0, 0.01, 0.5 * M_PI), 1e-4);
  ASSERT_GT(std::abs(a.force_n.x()), 1.0);
  const double tol = 1e-9 * a.force_n.norm();
  EXPECT_NEAR(b.force_n.y(), a.force_n.x(), tol);
  EXPECT_NEAR(b.force_n.x(), 0.0, tol);
  EXPECT_NEAR(b.force_n.z(), a.force_n.z(), tol);
  EXPECT_NEAR(b.torque_nm.x(), -a.torque_nm.y(), 1e-9 * a.torque_nm.norm());  // the axle is -x there
  EXPECT_NEAR(b.torque_nm.y(), 0.0, 1e-9 * a.torque_nm.norm());
}

TEST(TerrainBodies, TractionSumsAreAlongEachWheelsHeading) {
  // G and R sum the contact forces' components along the heading: turned with the wheel, they stay.
  for (const std::string model : {"rigid", "wong_reece"}) {
    const SceneConfig s = scene(model);
    const double x = model == "rigid" ? 0.0 : 1.0;
    auto along_x = makeTerrain(s, wheels(1)), along_y = makeTerrain(s, wheels(1));
    TerrainForces a, b;
    for (int k = 0; k < 20; ++k) {
      a = along_x->step(rolling(x, 0.0, 0.002 + 1e-4 * k), 1e-4);
      b = along_y->step(rolling(x, 0.0, 0.002 + 1e-4 * k, 0.5 * M_PI), 1e-4);
    }
    ASSERT_GT(a.gross_traction_n, 1.0) << model;
    if (model == "wong_reece") {
      EXPECT_LT(a.resistance_n, 0.0);  // (a driven wheel on hard ground has none)
    }
    EXPECT_NEAR(b.gross_traction_n, a.gross_traction_n, 1e-9 * a.gross_traction_n) << model;
    EXPECT_NEAR(b.resistance_n, a.resistance_n, 1e-9 * std::abs(a.resistance_n)) << model;
    EXPECT_NEAR(a.gross_traction_n + a.resistance_n, a.force_n.x(), 1e-9 * a.gross_traction_n) << model;
    EXPECT_NEAR(b.gross_traction_n + b.resistance_n, b.force_n.y(), 1e-9 * a.gross_traction_n) << model;
  }
}

TEST(TerrainBodies, TheWongReeceRutFieldShowsEachWheelsTrack) {
  const SceneConfig s = scene("wong_reece");
  auto t = makeTerrain(s, wheels(2));
  std::vector<TerrainForces> f;
  for (int k = 0; k < 100; ++k)
    t->step({rolling(1.0 + 1e-3 * k, -0.25, 0.01), rolling(1.0 + 1e-3 * k, 0.25, 0.02)}, 1e-4, f);
  std::vector<TerrainPoint> cloud;
  t->samplePoints(cloud);
  const double b = test_support::rigWheel().width_m;
  int left = 0, right = 0, between = 0;
  for (const TerrainPoint& p : cloud) {
    if (p.position_m.x() < 1.0 || p.position_m.x() > 1.09) continue;  // along the wheels' tracks
    if (p.position_m.z() >= 0.0) {
      between += std::abs(p.position_m.y()) < 0.25 - 0.5 * b - 0.01;
      continue;
    }
    const double depth = -p.position_m.z();
    if (std::abs(p.position_m.y() + 0.25) <= 0.5 * b + 0.01) {
      ++left;
      EXPECT_NEAR(depth, 0.01, 1e-6);
    } else if (std::abs(p.position_m.y() - 0.25) <= 0.5 * b + 0.01) {
      ++right;
      EXPECT_NEAR(depth, 0.02, 1e-6);
    } else {
      ADD_FAILURE() << "a rut outside the tracks at y = " << p.position_m.y();
    }
  }
  EXPECT_GT(left, 100);  // 9 cells along, about 15 across
  EXPECT_EQ(left, right);
  EXPECT_GT(between, 100);  // the soil between them untouched
}

TEST(TerrainBodies, ARutFieldOfTooManyCellsIsRefusedByName) {
  WongReeceConfig c;
  c.rut_cell_m = 1e-4;  // 60,000 x 4,800 cells over the default soil
  ValidationReport r;
  c.validate("terrain.wong_reece", r);
  ASSERT_EQ(r.problems().size(), 1u);
  EXPECT_NE(r.problems()[0].find("terrain.wong_reece.rut_cell_m"), std::string::npos) << r.problems()[0];
  c.rut_cell_m = 0.002;  // 3,000 x 240
  ValidationReport fine;
  c.validate("terrain.wong_reece", fine);
  EXPECT_TRUE(fine.problems().empty());
}

TEST(TerrainBodies, AWheelsWrenchInItsHubFrameDoesNotTurnWithIt) {
  // The hub frame: x the heading, y the axle, z up for a level axle; a wheel turned a quarter about
  // the vertical (heading +y, axle -x) reads in it what the straight wheel reads in world axes.
  const Eigen::Matrix3d turned = Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d hub = hubFrame(turned);
  EXPECT_NEAR((hub.col(0) - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((hub.col(1) + Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((hub.col(2) - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-15);
  EXPECT_TRUE(hubFrame(Eigen::Matrix3d::Identity()).isIdentity(0.0));
  const SceneConfig s = scene("wong_reece");
  auto straight = makeTerrain(s, wheels(1)), turning = makeTerrain(s, wheels(1));
  TerrainForces a, b;
  for (int k = 0; k < 20; ++k) {
    a = straight->step(rolling(1.0, 0.0, 0.002 + 1e-4 * k), 1e-4);
    b = turning->step(rolling(1.0, 0.0, 0.002 + 1e-4 * k, 0.5 * M_PI), 1e-4);
  }
  ASSERT_GT(a.force_n.x(), 1.0);
  const Eigen::Vector3d f = hub.transpose() * b.force_n, t = hub.transpose() * b.torque_nm;
  EXPECT_NEAR((f - a.force_n).norm(), 0.0, 1e-9 * a.force_n.norm());
  EXPECT_NEAR((t - a.torque_nm).norm(), 0.0, 1e-9 * a.torque_nm.norm());
}
