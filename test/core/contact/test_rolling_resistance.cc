// Rolling resistance (core/contact/rolling_resistance.h): the two models' laws, and a sphere on an incline,
// which rolling resistance alone holds while tan(slope) < mu_r (Ai et al. 2011's test).
#include <gtest/gtest.h>

#include "fedem_terramechanics/core/contact/rolling_resistance.h"
#include "fedem_terramechanics/core/dem/dem_system.h"

using namespace fedem_terramechanics::core;

TEST(RollingResistance, ConstantTorqueOpposesRelativeSpin) {
  const Eigen::Vector3d t = rollingResistanceTorque(0.1, 0.005, 10.0, Eigen::Vector3d(0, 3.0, 0));
  EXPECT_NEAR(t.y(), -0.1 * 0.005 * 10.0, 1e-15);
  EXPECT_EQ(rollingResistanceTorque(0.1, 0.005, 10.0, Eigen::Vector3d::Zero()).norm(), 0.0);
}

TEST(RollingResistance, TheSpringGrowsWithTheRotationAndStopsAtFullMobilisation) {
  const double mu_r = 0.3, eta = 0.3, r = 0.005, k_n = 2e4, f_n = 5.0, i_r = 1e-8, dt = 1e-5, w = 2.0;
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ(), omega(0, w, 0);
  const double k_r = 2.25 * mu_r * mu_r * r * r * k_n, limit = mu_r * r * f_n;
  Eigen::Vector3d spring = Eigen::Vector3d::Zero();
  Eigen::Vector3d t =
      elasticPlasticRollingTorque(mu_r, eta, r, k_n, f_n, i_r, INFINITY, n, omega, spring, dt);
  // One step: the spring is -k_r w dt, the dashpot -eta 2 sqrt(I_r k_r) w.
  EXPECT_NEAR(spring.y(), -k_r * w * dt, 1e-18);
  EXPECT_NEAR(t.y(), -k_r * w * dt - eta * 2.0 * std::sqrt(i_r * k_r) * w, 1e-15);
  EXPECT_EQ(spring.x(), 0.0);
  // Rotated far past the elastic range: the spring holds the limit, and the dashpot is off.
  for (int k = 0; k < 10000; ++k)
    t = elasticPlasticRollingTorque(mu_r, eta, r, k_n, f_n, i_r, INFINITY, n, omega, spring, dt);
  EXPECT_NEAR(spring.norm(), limit, 1e-15);
  EXPECT_NEAR(t.y(), -limit, 1e-15);
  // Turning back unloads it elastically at once.
  const Eigen::Vector3d back =
      elasticPlasticRollingTorque(mu_r, eta, r, k_n, f_n, i_r, INFINITY, n, -omega, spring, dt);
  EXPECT_NEAR(spring.y(), -limit + k_r * w * dt, 1e-15);
  EXPECT_GT(back.y(), spring.y());  // the dashpot now works against the reversed rotation
}

TEST(RollingResistance, TheDashpotIsCappedBelowTheExplicitLimit) {
  const double mu_r = 0.3, r = 0.005, k_n = 2e4, f_n = 5.0, i_r = 1e-8, dt = 1e-5, w = 2.0, c_max = 1e-9;
  Eigen::Vector3d spring = Eigen::Vector3d::Zero();
  const Eigen::Vector3d t = elasticPlasticRollingTorque(
      mu_r, 1.0, r, k_n, f_n, i_r, c_max, Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0, w, 0), spring, dt);
  EXPECT_NEAR(t.y(), spring.y() - c_max * w, 1e-18);
}

TEST(RollingResistance, TwistAboutTheNormalIsNotResistedAndTheSpringFollowsTheContactPlane) {
  const double mu_r = 0.3, r = 0.005, k_n = 2e4, f_n = 5.0, i_r = 1e-8, dt = 1e-5;
  Eigen::Vector3d spring = Eigen::Vector3d::Zero();
  const Eigen::Vector3d t =
      elasticPlasticRollingTorque(mu_r, 0.3, r, k_n, f_n, i_r, INFINITY, Eigen::Vector3d::UnitZ(),
                                  Eigen::Vector3d(0, 0, 50.0), spring, dt);
  EXPECT_EQ(t.norm(), 0.0);
  EXPECT_EQ(spring.norm(), 0.0);
  // A spring in the x-y plane, then the contact turns by 0.1 rad about y: the spring turns with it.
  spring = Eigen::Vector3d(1e-4, 0, 0);
  const Eigen::Vector3d n = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()) * Eigen::Vector3d::UnitZ();
  elasticPlasticRollingTorque(mu_r, 0.3, r, k_n, f_n, i_r, INFINITY, n, Eigen::Vector3d::Zero(), spring, dt);
  EXPECT_NEAR(spring.dot(n), 0.0, 1e-18);
  EXPECT_NEAR(spring.norm(), 1e-4, 1e-16);
}

namespace {
const double kR = 0.006, kRho = 2400.0;

struct Travel {
  double half, end;  // down the slope at duration / 2 and at duration [m]
};

// A sphere set on a plane inclined by `slope` (descending along +x): how far it has travelled down
// the slope.
Travel travelOnIncline(double slope, RollingModel model, double mu_r, double duration) {
  DemConfig c;
  c.particle_material = Material{1e8, 0.3, kRho};
  c.time_step_s = 1e-5;
  DemSystem dem(c);
  const Eigen::AngleAxisd tilt(slope, Eigen::Vector3d::UnitY());
  TriangleMesh m;
  for (const Eigen::Vector3d& v :
       {Eigen::Vector3d(-10, -10, 0), Eigen::Vector3d(10, -10, 0), Eigen::Vector3d(0, 10, 0)})
    m.vertices.push_back(tilt * v);
  m.triangles = {{0, 1, 2}};
  ContactPairParams wall;
  wall.friction = 0.8;  // well above tan(slope): only rolling is in question
  wall.restitution = 0.3;
  wall.rolling_friction = mu_r;
  wall.rolling_model = model;
  dem.addSurface(std::make_shared<MeshSurface>("incline", m, 0), c.particle_material, wall);
  const Eigen::Vector3d normal = tilt * Eigen::Vector3d::UnitZ(), down = tilt * Eigen::Vector3d::UnitX();
  // Resting on the plane at about its equilibrium overlap under the normal part of its weight.
  dem.particles().add((kR - 1.5e-6) * normal, kR, kRho);
  const Eigen::Vector3d x0 = dem.particles().position[0];
  const int steps = int(duration / c.time_step_s);
  Travel t{0, 0};
  for (int i = 0; i < steps; ++i) {
    dem.step();
    if (i == steps / 2) t.half = (dem.particles().position[0] - x0).dot(down);
  }
  t.end = (dem.particles().position[0] - x0).dot(down);
  return t;
}
}  // namespace

TEST(RollingResistance, TheSpringHoldsASphereOnAnInclineBelowTheLimitAndLetsItRollAbove) {
  const double mu_r = 0.3, t = 0.3;
  // Held: the spring takes the torque m g R sin(slope) < mu_r R m g cos(slope). It winds up by
  // R M / k_r = 2.7 um of rolling and the Mindlin spring by 0.45 um of slip, then the sphere stays.
  const Travel held = travelOnIncline(std::atan(0.8 * mu_r), RollingModel::kElasticPlastic, mu_r, t);
  EXPECT_LT(std::abs(held.end), 6e-6) << held.end;
  EXPECT_LT(std::abs(held.end - held.half), 1e-9) << "still moving: " << held.half << " -> " << held.end;
  // Rolling at full mobilisation: (I / R + m R) a = m g R sin - mu_r R m g cos, a = (5/7) g (sin - mu_r cos).
  const double slope = std::atan(1.3 * mu_r);
  const double a = 5.0 / 7.0 * 9.81 * (std::sin(slope) - mu_r * std::cos(slope));
  const double rolled = travelOnIncline(slope, RollingModel::kElasticPlastic, mu_r, t).end;
  EXPECT_NEAR(rolled, 0.5 * a * t * t, 0.03 * 0.5 * a * t * t);
}

TEST(RollingResistance, TheConstantTorqueCannotHoldASphereThatTheSpringHolds) {
  // Why the spring exists: without state the torque is only ever a fraction of what stops the spin
  // (or it chatters), so below the limit the sphere still creeps down the slope.
  const double mu_r = 0.3;
  const Travel crept = travelOnIncline(std::atan(0.8 * mu_r), RollingModel::kConstantTorque, mu_r, 0.3);
  const Travel held = travelOnIncline(std::atan(0.8 * mu_r), RollingModel::kElasticPlastic, mu_r, 0.3);
  EXPECT_GT(crept.end - crept.half, 1e-5) << "constant torque: " << crept.half << " -> " << crept.end << " m";
  EXPECT_GT(crept.end - crept.half, 1000.0 * std::abs(held.end - held.half));
}
