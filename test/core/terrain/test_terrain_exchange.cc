// A terrain driven from outside (co-simulation): the single-wheel rig through the exchange is the rig
// in process, a longer period is the mean of its steps, and bad exchanges are refused by name.
#include <gtest/gtest.h>

#include "../test_wheels.h"
#include "fedem_terramechanics/core/rig/wheel_simulation.h"
#include "fedem_terramechanics/core/terrain/terrain_exchange.h"
#include "fedem_terramechanics/core/terrain/terrain_factory.h"

using namespace fedem_terramechanics::core;

namespace {
SceneConfig scene(const std::string& model) {
  SceneConfig s;
  s.terrain.model = model;
  s.terrain.rigid.x_start_m = -1.0;
  s.terrain.wong_reece.soil = "lete_sand";
  s.terrain.wong_reece.x_start_m = 0.5;
  s.rig.initial_x_m = 0.3;  // on the strip, 0.2 m before the soil (wong_reece)
  s.integrator.time_step_s = 1e-4;
  return s;
}
}  // namespace

TEST(TerrainExchange, TheRigDrivenThroughTheExchangeIsTheRigInProcess) {
  // The rig's wheel's kinematics at each of its steps, sent through an exchange one step long to a
  // terrain of its own: the rig's forces, bit for bit, on hard ground and onto the soil.
  for (const std::string model : {"rigid", "wong_reece"}) {
    const SceneConfig s = scene(model);
    WheelSimulation rig(s, test_support::rigWheel());
    TerrainExchange outside(makeTerrain(s, rig.wheel(), rig.verticalMass()), s.integrator.time_step_s,
                            s.integrator.time_step_s);
    int touching = 0;
    for (int k = 0; k < 20000; ++k) {
      if (rig.state().phase == RigPhase::kDriving && rig.state().command.angular_velocity_rad_s == 0.0)
        rig.setCommand({3.0, 0.8 * 3.0 * rig.wheel().radius_m});
      const WheelKinematics kin = rig.kinematics();
      const TerrainForces f = outside.exchange(outside.time(), {kin}).front();
      rig.step();
      const WheelReport& r = rig.report();
      ASSERT_EQ(f.force_n, r.force_n) << model << ", step " << k;
      ASSERT_EQ(f.torque_nm, r.torque_nm) << model << ", step " << k;
      ASSERT_EQ(f.gross_traction_n, r.gross_traction_n) << model << ", step " << k;
      ASSERT_EQ(f.contacts, r.contacts) << model << ", step " << k;
      touching += f.contacts > 0;
    }
    EXPECT_GT(touching, 15000) << model;
    if (model == "wong_reece") {
      EXPECT_GT(rig.state().x_m, 0.5 + rig.wheel().radius_m);  // onto the soil
    }
  }
}

TEST(TerrainExchange, ALongerPeriodAnswersTheMeanOfItsStepsWithTheBodiesMovingOn) {
  const SceneConfig s = scene("wong_reece");
  const double dt = s.integrator.time_step_s;
  const std::vector<TerrainBody> two{{test_support::rigWheel(), 20.0, 0.0},
                                     {test_support::rigWheel(), 30.0, 0.0}};
  TerrainExchange coarse(makeTerrain(s, two), dt, 5 * dt), fine(makeTerrain(s, two), dt, dt),
      again(makeTerrain(s, two), dt, 5 * dt);
  EXPECT_EQ(coarse.stepsPerExchange(), 5);
  // Two wheels on the soil, driven at slip 0.25 and sinking slowly.
  std::vector<WheelKinematics> bodies(2);
  for (int b = 0; b < 2; ++b) {
    bodies[b].pose = Eigen::Translation3d(1.0, b ? 0.2 : -0.2, 0.16 - 0.01) *
                     Eigen::AngleAxisd(0.1 * b, Eigen::Vector3d::UnitY());
    bodies[b].linear_velocity = Eigen::Vector3d(0.3, 0.0, -0.01);
    bodies[b].angular_velocity = Eigen::Vector3d(0.0, 0.3 / (0.75 * 0.16), 0.0);
  }
  for (int e = 0; e < 20; ++e) {
    const double t0 = coarse.time();
    std::vector<WheelKinematics> now(2);
    for (int b = 0; b < 2; ++b) now[b] = movedOn(bodies[b], t0);
    const std::vector<TerrainForces> mean = coarse.exchange(t0, now);
    EXPECT_EQ(again.exchange(t0, now)[1].force_n, mean[1].force_n);  // it replays bit for bit
    std::vector<TerrainForces> sum(2);
    for (int k = 0; k < 5; ++k) {
      std::vector<WheelKinematics> at(2);
      for (int b = 0; b < 2; ++b) at[b] = movedOn(now[b], k * dt);
      const std::vector<TerrainForces>& f = fine.exchange(fine.time(), at);
      for (int b = 0; b < 2; ++b) {
        sum[b].force_n += f[b].force_n;
        sum[b].torque_nm += f[b].torque_nm;
      }
    }
    for (int b = 0; b < 2; ++b) {
      EXPECT_NEAR((sum[b].force_n / 5 - mean[b].force_n).norm(), 0.0, 1e-9 * mean[b].force_n.norm()) << e;
      EXPECT_NEAR((sum[b].torque_nm / 5 - mean[b].torque_nm).norm(), 0.0, 1e-9 * mean[b].torque_nm.norm())
          << e;
      EXPECT_GT(mean[b].force_n.z(), 10.0);
      EXPECT_NEAR(mean[b].sinkage_m, 0.01 + 0.01 * t0, 1e-9);  // at the exchange's start
    }
  }
  EXPECT_NEAR(coarse.time(), 100 * dt, 1e-15);
}

TEST(TerrainExchange, ExchangesOutOfOrderMiscountedOrNotFiniteAreRefusedByName) {
  const SceneConfig s = scene("rigid");
  const double dt = s.integrator.time_step_s;
  EXPECT_THROW(TerrainExchange(makeTerrain(s, {{test_support::rigWheel(), 20.0, 0.0}}), dt, 2.5 * dt),
               ConfigError);
  EXPECT_THROW(TerrainExchange(nullptr, dt, dt), ConfigError);
  TerrainExchange x(makeTerrain(s, {{test_support::rigWheel(), 20.0, 0.0}}), dt, 2 * dt, 0.25, 20.0);
  WheelKinematics k;
  k.pose.translation() = Eigen::Vector3d(0.0, 0.0, 0.159);
  x.exchange(0.0, {k});
  const auto refused = [&](double stamp, const std::vector<WheelKinematics>& b, const std::string& says) {
    try {
      x.exchange(stamp, b);
      ADD_FAILURE() << "accepted: " << says;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  refused(0.0, {k}, "an exchange stamped t = 0 s; the terrain is at t = 0.0002 s");
  refused(2 * dt, {k, k}, "an exchange of 2 bodies; the terrain carries 1");
  WheelKinematics bad = k;
  bad.linear_velocity.x() = NAN;
  refused(2 * dt, {bad}, "body 0 of the exchange at t = 0.0002 s has a pose or twist that is not finite");
  WheelKinematics fast = k;
  fast.linear_velocity = Eigen::Vector3d(16.001, 0.0, -12.0);
  refused(
      2 * dt, {fast},
      "body 0 of the exchange at t = 0.0002 s moves at 20.0008 m/s, faster than guards.max_speed_m_s = 20");
  EXPECT_NEAR(x.time(), 2 * dt, 1e-18);  // nothing refused was stepped
  x.exchange(2 * dt, {k});
}

TEST(TerrainExchange, ABodyMovesOnWithItsTwistHeld) {
  WheelKinematics k;
  k.pose = Eigen::Translation3d(1.0, 2.0, 3.0) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ());
  k.linear_velocity = Eigen::Vector3d(0.5, -0.2, 0.1);
  k.angular_velocity = Eigen::Vector3d(0.0, 2.0, 0.0);  // 2 rad/s about world +y
  const WheelKinematics m = movedOn(k, 0.25);
  EXPECT_TRUE(m.pose.translation().isApprox(Eigen::Vector3d(1.125, 1.95, 3.025), 1e-15));
  const Eigen::Matrix3d turned =
      Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()).toRotationMatrix() * k.pose.linear();
  EXPECT_TRUE(m.pose.linear().isApprox(turned, 1e-15));
  EXPECT_EQ(m.linear_velocity, k.linear_velocity);
  EXPECT_EQ(m.angular_velocity, k.angular_velocity);
  EXPECT_TRUE(movedOn(k, 0.0).pose.isApprox(k.pose, 0.0));
}

TEST(TerrainExchange, ARestoredExchangeGoesOnBitForBitAndAMisfitIsRefused) {
  // Two wheels rolling into the Wong-Reece soil (a rut that evolves), saved after 30 exchanges: a
  // second exchange restored from it answers the next 30 as the first does.
  const SceneConfig s = scene("wong_reece");
  const double dt = s.integrator.time_step_s;
  const std::vector<TerrainBody> two{{test_support::rigWheel(), 20.0, 0.0},
                                     {test_support::rigWheel(), 30.0, 0.0}};
  TerrainExchange first(makeTerrain(s, two), dt, 4 * dt), second(makeTerrain(s, two), dt, 4 * dt);
  std::vector<WheelKinematics> bodies(2);
  for (int b = 0; b < 2; ++b) {
    bodies[b].pose = Eigen::Translation3d(0.45, b ? 0.2 : -0.2, 0.15);
    bodies[b].linear_velocity = Eigen::Vector3d(0.3, 0.0, -0.01);
    bodies[b].angular_velocity = Eigen::Vector3d(0.0, 2.5, 0.0);
  }
  const auto at = [&](double t) {
    return std::vector<WheelKinematics>{movedOn(bodies[0], t), movedOn(bodies[1], t)};
  };
  for (int e = 0; e < 30; ++e) first.exchange(first.time(), at(first.time()));
  ByteWriter w;
  first.saveState(w);
  ByteReader r(w.bytes(), "test");
  second.restoreState(r);
  EXPECT_TRUE(r.atEnd());
  EXPECT_EQ(second.time(), first.time());
  for (int e = 0; e < 30; ++e) {
    const std::vector<TerrainForces> a = first.exchange(first.time(), at(first.time()));
    const std::vector<TerrainForces>& b = second.exchange(second.time(), at(second.time()));
    for (int k = 0; k < 2; ++k) {
      ASSERT_EQ(a[k].force_n, b[k].force_n) << e;
      ASSERT_EQ(a[k].sinkage_m, b[k].sinkage_m) << e;
    }
  }
  EXPECT_GT(first.exchange(first.time(), at(first.time()))[0].force_n.z(), 10.0);  // in the soil
  // Another period, or another terrain's state: refused, and the exchange is as it was.
  TerrainExchange other(makeTerrain(s, two), dt, 2 * dt);
  ByteReader again(w.bytes(), "test");
  EXPECT_THROW(other.restoreState(again), Error);
  EXPECT_EQ(other.time(), 0.0);
  SceneConfig rigid = scene("rigid");
  TerrainExchange hard(makeTerrain(rigid, two), dt, 4 * dt);
  ByteReader third(w.bytes(), "test");
  EXPECT_THROW(hard.restoreState(third), Error);
  EXPECT_EQ(hard.time(), 0.0);
}
