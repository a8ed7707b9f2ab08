// The DEM engine: grid contact detection against brute force, impacts through the engine, energy
// conservation without dissipation, and the force balance of a resting bed.
#include <gtest/gtest.h>

#include <random>

#include "fedem_terramechanics/core/dem/dem_system.h"

using namespace fedem_terramechanics::core;

namespace {
Particles randomSet(int n, double box, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, box), r(0.005, 0.007);
  Particles p;
  for (int i = 0; i < n; ++i) p.add({u(rng), u(rng), u(rng)}, r(rng), 2400.0);
  return p;
}
}  // namespace

TEST(NeighborList, GridEqualsBruteForceOnARandomPolydisperseSet) {
  const Particles p = randomSet(3000, 0.25, 7);
  NeighborList list(0.001);
  list.build(p);
  const auto grid = list.pairs(), brute = bruteForcePairs(p, 0.001);
  EXPECT_GT(brute.size(), 1000u);
  EXPECT_EQ(grid, brute);
}

// In cell order the list is built from half the stencil (each pair looked at once): the same pairs.
TEST(NeighborList, GridEqualsBruteForceInCellOrder) {
  Particles p = randomSet(6000, 0.25, 11);
  NeighborList list(0.001);
  Eigen::Vector3d lo = p.position[0], hi = lo;
  for (const auto& x : p.position) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  p.permute(list.cellOrder(p, lo, hi));
  list.build(p, lo, hi);
  const auto grid = list.pairs(), brute = bruteForcePairs(p, 0.001);
  EXPECT_GT(brute.size(), 4000u);
  EXPECT_EQ(grid, brute);
  for (int s = 0; s < list.slabCount(); ++s) EXPECT_LE(list.slabBegin(s), list.slabBegin(s + 1));
}

TEST(NeighborList, RebuildsOnlyAfterHalfTheSkin) {
  Particles p = randomSet(100, 0.1, 3);
  NeighborList list(0.002);
  list.build(p);
  p.position[5].x() += 0.0009;
  EXPECT_FALSE(list.needsRebuild(p));
  p.position[5].x() += 0.0002;
  EXPECT_TRUE(list.needsRebuild(p));
}

TEST(DemSystem, HeadOnImpactRestitutionThroughTheEngine) {
  for (double e : {0.2, 0.5, 0.8}) {
    DemConfig c;
    c.gravity_m_s2.setZero();
    c.particle_contact.restitution = e;
    c.time_step_s = 5e-8;
    DemSystem dem(c);
    dem.particles().add({0, 0, 0}, 0.006, 2400);
    dem.particles().add({0.0125, 0, 0}, 0.006, 2400);
    dem.particles().velocity[0] = {0.25, 0, 0};
    dem.particles().velocity[1] = {-0.25, 0, 0};
    for (int i = 0; i < 80000; ++i) dem.step();
    const double rebound = dem.particles().velocity[1].x() - dem.particles().velocity[0].x();
    EXPECT_NEAR(rebound / 0.5, e, 0.01) << "e = " << e;
    EXPECT_NEAR(dem.particles().velocity[0].x() + dem.particles().velocity[1].x(), 0.0, 1e-12);  // momentum
  }
}

TEST(DemSystem, EnergyIsConservedWithoutDampingOrFriction) {
  DemConfig c;
  c.particle_material.youngs_modulus_pa = 1e8;
  c.gravity_m_s2.setZero();
  c.particle_contact.restitution = 1.0;
  c.particle_contact.friction = 0.0;
  c.time_step_s = 2e-6;
  DemSystem dem(c);
  ContactPairParams wall;
  wall.restitution = 1.0;
  wall.friction = 0.0;
  auto box = std::make_shared<MeshSurface>("box", makeOpenBoxMesh({0, 0, 0}, {0.1, 0.1, 0.1}, 2), 0);
  dem.addSurface(box, c.particle_material, wall);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> v(-0.5, 0.5);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) {
        dem.particles().add({0.015 + 0.023 * i, 0.015 + 0.023 * j, 0.015 + 0.023 * k}, 0.006, 2400);
        dem.particles().velocity.back() = {v(rng), v(rng), -std::abs(v(rng))};  // the box has no lid
      }
  const double e0 = dem.particles().kineticEnergy();
  int collisions = 0;
  for (int s = 0; s < 100000; ++s) {
    dem.step();
    collisions += dem.pairContacts() > 0;
  }
  EXPECT_GT(collisions, 1000);  // steps with contacts: many collisions happened
  EXPECT_NEAR(dem.particles().kineticEnergy(), e0, 2e-3 * e0);
}

TEST(DemSystem, ARestingBedIsCarriedByItsFloorAndWalls) {
  DemConfig c;
  c.particle_material.youngs_modulus_pa = 1e7;  // soft, so that the test settles in few steps
  c.particle_contact.restitution = 0.3;
  c.particle_contact.friction = 0.3;
  c.time_step_s = 2e-5;
  DemSystem dem(c);
  ContactPairParams wall;
  wall.restitution = 0.3;
  wall.friction = 0.3;
  const int floor = dem.addSurface(
      std::make_shared<MeshSurface>("bin", makeOpenBoxMesh({0, 0, 0}, {0.08, 0.08, 0.2}, 3), 0),
      c.particle_material, wall);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> r(0.005, 0.007), jitter(-0.0015, 0.0015);
  double weight = 0;
  for (int k = 0; k < 6; ++k)
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j) {
        // Jittered columns collapse into a disordered bed. (One draw after another: a call's arguments
        // are evaluated in an order each compiler chooses, and the bed must not depend on it.)
        const double radius = r(rng), jx = jitter(rng), jy = jitter(rng);
        dem.particles().add({0.009 + 0.0155 * i + jx, 0.009 + 0.0155 * j + jy, 0.01 + 0.016 * k}, radius,
                            2400);
        weight += dem.particles().mass.back() * 9.81;
      }
  try {
    for (int s = 0; s < 60000; ++s) dem.step();  // 1.2 s
  } catch (const std::exception& e) {
    FAIL() << e.what();
  }
  const DemSurface& bin = dem.surface(floor);
  EXPECT_NEAR(bin.force_n.z(), -weight, 0.005 * weight);  // the bin pushes up with the bed's weight
  EXPECT_LT(dem.particles().kineticEnergy(), 1e-6 * weight * 0.1);
  EXPECT_GE(bin.contacts, 25);
}
