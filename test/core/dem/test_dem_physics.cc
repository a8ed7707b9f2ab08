// Single-sphere analytics through the DEM engine: oblique impact, sliding to rolling, rolling
// resistance, and the same rebound from one big triangle, a tessellated plane and Hertz theory.
#include <gtest/gtest.h>

#include "fedem_terramechanics/core/bed/bed_generation.h"
#include "fedem_terramechanics/core/dem/dem_system.h"

using namespace fedem_terramechanics::core;

namespace {
const double kR = 0.006, kRho = 2400.0;

DemConfig softConfig(double dt = 1e-5) {
  DemConfig c;
  c.particle_material = Material{1e8, 0.3, kRho};
  c.time_step_s = dt;
  return c;
}

std::shared_ptr<MeshSurface> bigTriangle() {
  TriangleMesh m;
  m.vertices = {{-10, -10, 0}, {10, -10, 0}, {0, 10, 0}};
  m.triangles = {{0, 1, 2}};
  return std::make_shared<MeshSurface>("big", m, 0);
}

std::shared_ptr<MeshSurface> finePlane() {
  return std::make_shared<MeshSurface>("fine", makeRectangleMesh(-1, 1, -1, 1, 0.0, 100, 100), 0);
}
}  // namespace

TEST(DemPhysics, ObliqueImpactInGrossSlidingMatchesTheClosedForm) {
  const double mu = 0.1, e = 0.5, vt = 1.0, vn = 0.5;
  DemConfig c = softConfig(2e-7);
  c.gravity_m_s2.setZero();
  DemSystem dem(c);
  ContactPairParams wall;
  wall.friction = mu;
  wall.restitution = e;
  dem.addSurface(bigTriangle(), c.particle_material, wall);
  dem.particles().add({0, 0, kR + 1e-5}, kR, kRho);
  dem.particles().velocity[0] = {vt, 0, -vn};
  for (int i = 0; i < 200000 && dem.particles().position[0].z() < kR + 2e-5; ++i) dem.step();
  // Coulomb throughout: the impulse ratio is mu; the spin follows from the tangential impulse.
  const Particles& p = dem.particles();
  ASSERT_GT(p.velocity[0].z(), 0.0);
  EXPECT_NEAR(p.velocity[0].z(), e * vn, 0.01 * vn);
  EXPECT_NEAR(p.velocity[0].x(), vt - mu * (1 + e) * vn, 0.01 * mu * (1 + e) * vn + 1e-3);
  EXPECT_NEAR(p.angular_velocity[0].y(), 2.5 * mu * (1 + e) * vn / kR, 0.02 * 2.5 * mu * (1 + e) * vn / kR);
}

TEST(DemPhysics, ASlidingSphereEndsRollingAtFiveSevenths) {
  DemConfig c = softConfig();
  DemSystem dem(c);
  ContactPairParams wall;
  wall.friction = 0.3;
  wall.restitution = 0.3;
  dem.addSurface(bigTriangle(), c.particle_material, wall);
  const double m = kRho * 4.0 / 3.0 * M_PI * kR * kR * kR;
  const double settle = std::pow(3 * m * 9.81 / (4 * 1e8 / (1 - 0.09) / 2 * std::sqrt(kR)), 2.0 / 3.0);
  dem.particles().add({0, 0, kR - settle}, kR, kRho);
  for (int i = 0; i < 2000; ++i) dem.step();  // rest on the plane first
  const double v0 = 0.5;
  dem.particles().velocity[0] = {v0, 0, 0};
  dem.resetEnergyBudget();
  for (int i = 0; i < 40000; ++i) dem.step();  // 0.4 s: sliding stops after 2 v0 / (7 mu g) = 0.05 s
  const Particles& p = dem.particles();
  EXPECT_NEAR(p.velocity[0].x(), 5.0 / 7.0 * v0, 0.01 * v0);
  EXPECT_NEAR(p.angular_velocity[0].y() * kR, p.velocity[0].x(), 0.01 * v0);
}

TEST(DemPhysics, RollingResistanceDeceleratesAsPredicted) {
  for (RollingModel model : {RollingModel::kConstantTorque, RollingModel::kElasticPlastic}) {
    const double mu_r = 0.05, v0 = 0.5, duration = 0.5;
    DemConfig c = softConfig();
    DemSystem dem(c);
    ContactPairParams wall;
    wall.friction = 0.5;
    wall.restitution = 0.3;
    wall.rolling_friction = mu_r;
    wall.rolling_model = model;
    dem.addSurface(bigTriangle(), c.particle_material, wall);
    dem.particles().add({0, 0, kR - 2e-6}, kR, kRho);
    for (int i = 0; i < 2000; ++i) dem.step();
    dem.particles().velocity[0] = {v0, 0, 0};
    dem.particles().angular_velocity[0] = {0, v0 / kR, 0};  // already rolling
    dem.resetEnergyBudget();
    const int steps = int(duration / c.time_step_s);
    for (int i = 0; i < steps; ++i) dem.step();
    // Rolling: (I/R + m R) a = -mu_r R m g, so a = -(5/7) mu_r g (the spring at its limit throughout).
    const double expected = v0 - 5.0 / 7.0 * mu_r * 9.81 * duration;
    EXPECT_NEAR(dem.particles().velocity[0].x(), expected, 0.02 * (v0 - expected)) << rollingModelName(model);
  }
}

TEST(DemPhysics, SameReboundFromATriangleATessellatedPlaneAndHertzTheory) {
  const double v0 = 0.4;
  struct Result {
    double peak, rebound;
  };
  auto drop = [&](std::shared_ptr<MeshSurface> s, double x, double y) {
    DemConfig c = softConfig(2e-8);
    c.gravity_m_s2.setZero();
    DemSystem dem(c);
    ContactPairParams wall;
    wall.restitution = 1.0;
    wall.friction = 0.3;
    const int si = dem.addSurface(s, c.particle_material, wall);
    dem.particles().add({x, y, kR + 1e-7}, kR, kRho);
    dem.particles().velocity[0] = {0, 0, -v0};
    Result r{0, 0};
    for (int i = 0; i < 400000 && dem.particles().position[0].z() < kR + 2e-7; ++i) {
      dem.step();
      r.peak = std::max(r.peak, dem.surface(si).force_n.norm());
    }
    r.rebound = dem.particles().velocity[0].z();
    return r;
  };
  const Material m = softConfig().particle_material;
  const double e_star = 1.0 / ((1 - 0.09) / m.youngs_modulus_pa * 2),
               mass = kRho * 4.0 / 3.0 * M_PI * kR * kR * kR;
  const double d_max = std::pow(15 * mass * v0 * v0 / (16 * e_star * std::sqrt(kR)), 0.4);
  const double f_max = 4.0 / 3.0 * e_star * std::sqrt(kR) * std::pow(d_max, 1.5);
  const Result big = drop(bigTriangle(), 0.0, 0.0);
  EXPECT_NEAR(big.peak, f_max, 0.005 * f_max);
  EXPECT_NEAR(big.rebound, v0, 1e-3 * v0);
  // Face, edge and vertex of the 20 mm grid, and the diagonal edge.
  for (const auto& xy :
       {std::pair<double, double>{0.005, 0.013}, {0.02, 0.013}, {0.02, 0.04}, {0.01, 0.01}}) {
    const Result fine = drop(finePlane(), xy.first, xy.second);
    EXPECT_NEAR(fine.peak, big.peak, 1e-6 * big.peak) << xy.first << " " << xy.second;
    EXPECT_NEAR(fine.rebound, big.rebound, 1e-9) << xy.first << " " << xy.second;
  }
}

TEST(DemPhysics, ASphereDraggedAcrossTrianglesKeepsItsSpring) {
  // A sphere resting on a plate that slides along x: it sticks, its spring grows, and crossing from
  // triangle to triangle of a fine plate changes nothing against one big triangle.
  auto run = [](std::shared_ptr<MeshSurface> plate) {
    DemConfig c = softConfig();
    DemSystem dem(c);
    ContactPairParams wall;
    wall.friction = 1.0;
    wall.restitution = 0.3;
    const int si = dem.addSurface(plate, c.particle_material, wall);
    dem.particles().add({0.003, 0.0031, kR - 2e-6}, kR, kRho);
    std::vector<double> fx;
    const Eigen::Vector3d v(0.05, 0, 0);
    for (int i = 0; i < 20000; ++i) {
      const double t = dem.time();
      const double speed = t < 0.02 ? 0.0 : 1.0;  // rest, then drag
      plate->setMotion(Eigen::Isometry3d(Eigen::Translation3d(speed * v.x() * (t - 0.02) * (t > 0.02), 0, 0)),
                       speed * v, Eigen::Vector3d::Zero());
      dem.step();
      fx.push_back(dem.surface(si).force_n.x());
    }
    return std::make_pair(fx, dem.particles().position[0].x());
  };
  const auto big = run(bigTriangle());
  const auto fine = run(finePlane());
  // The sphere is carried (rolling at about 2/7 of the plate speed) while its contact point moves
  // 6 mm across the plate, over the x = 0 edge and a diagonal of the 20 mm grid.
  EXPECT_GT(big.second, 0.003 + 0.001);
  for (std::size_t i = 0; i < big.first.size(); ++i)
    ASSERT_NEAR(fine.first[i], big.first[i], 1e-9) << "step " << i;
}

TEST(DemPhysics, RollingResistanceDoesNotChatterAtRest) {
  // A sphere resting on a plane with rolling friction: the torque brings its spin to rest and keeps
  // it there instead of reversing it every step.
  DemConfig c = softConfig();
  DemSystem dem(c);
  ContactPairParams wall;
  wall.friction = 0.5;
  wall.restitution = 0.3;
  wall.rolling_friction = 0.1;
  dem.addSurface(bigTriangle(), c.particle_material, wall);
  dem.particles().add({0, 0, kR - 2e-6}, kR, kRho);
  dem.particles().angular_velocity[0] = {0, 1e-3, 0};
  dem.resetEnergyBudget();
  double worst = 0;
  for (int i = 0; i < 20000; ++i) {
    dem.step();
    if (i > 10000) worst = std::max(worst, dem.particles().angular_velocity[0].norm());
  }
  // With the constant torque alone the spin would flip by mu_r R F_n dt / I = 4e-3 rad/s every step.
  EXPECT_LT(worst, 1e-6);
}

TEST(DemPhysics, AFrictionalBedWithRollingResistanceDoesNotCreepUpward) {
  // A bed packed without friction, then given sliding friction 0.8 and rolling friction 0.5 (the
  // package's calibrated sand): it may only settle further. When every contact's rolling torque could
  // take the whole torque that stops the relative spin in one step, the caps of a sphere's several
  // contacts together reversed its spin each step, and the bed crept upward, gaining potential energy.
  BedGenerationConfig gen;
  gen.box_hi = Eigen::Vector3d(0.2, 0.12, 0.12);
  const GeneratedBed bed = generateBed("hierarchical", gen);
  DemConfig c;
  c.particle_material = Material{1e8, 0.3, 2400};
  c.particle_contact.friction = 0.0;
  c.particle_contact.restitution = 0.3;
  c.time_step_s = 2e-5;
  c.impact_speed_m_s = 0.8;
  c.domain_lo = gen.box_lo - Eigen::Vector3d::Constant(0.05);
  c.domain_hi = gen.box_hi + Eigen::Vector3d::Constant(0.05);
  DemSystem dem(c);
  ContactPairParams wall;
  wall.friction = 0.3;
  wall.restitution = 0.3;
  dem.addSurface(std::make_shared<MeshSurface>("bin", makeOpenBoxMesh(gen.box_lo, gen.box_hi, 8), 0),
                 Material{7.5e10, 0.3, 2400}, wall);
  for (const auto& s : bed.spheres) dem.particles().add(s.position_m, s.radius_m, 2400);
  ASSERT_GT(dem.particles().size(), 1000u);
  for (int k = 0; k < 15000; ++k) dem.step();  // 0.3 s without friction
  ContactPairParams own = c.particle_contact;
  own.friction = 0.8;
  own.rolling_friction = 0.5;
  dem.setParticleContact(own);
  dem.resetEnergyBudget();
  for (int k = 0; k < 2500; ++k) dem.step();  // the switch's transient
  const double pe0 = dem.potentialEnergy();
  double weight = 0.0;
  for (double m : dem.particles().mass) weight += 9.81 * m;
  for (int k = 0; k < 20000; ++k) dem.step();  // 0.4 s at rest (a guard would throw)
  // Rising by a micrometre on average would be weight * 1e-6 J.
  EXPECT_LT(dem.potentialEnergy() - pe0, 0.1 * weight * 1e-6)
      << "the bed's mass centre rose " << (dem.potentialEnergy() - pe0) / weight * 1e6 << " um";
}
