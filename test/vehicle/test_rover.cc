// The rover from its URDF on a terrain: at rest its wheels carry its weight, split between the axles
// as the statics of its centre of mass say; driven straight it does not yaw; bad set-ups are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/core/rig/wheel.h"
#include "fedem_terramechanics/core/terrain/wong_reece.h"
#include "fedem_terramechanics/vehicle/rover_simulation.h"
#include "fedem_terramechanics/vehicle/skid_steer.h"

using namespace fedem_terramechanics;

namespace {
std::string read(const std::string& rel) {
  std::ifstream in(std::string(FEDEM_SOURCE_DIR) + "/" + rel);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
const std::vector<std::string> kWheels{"wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr"};

core::SceneConfig hardGround() {
  core::SceneConfig s;
  s.terrain.model = "rigid";
  s.terrain.rigid.x_start_m = -1.0;
  s.terrain.rigid.length_m = 4.0;
  s.terrain.rigid.width_m = 1.2;
  s.integrator.time_step_s = 1e-4;
  return s;
}

vehicle::RoverConfig rover() {
  vehicle::RoverConfig c;
  c.wheel_links = kWheels;
  return c;
}

// Each wheel's mean vertical force over `seconds` of the rover's run.
std::vector<double> meanVerticalForces(vehicle::RoverSimulation& sim, double seconds) {
  std::vector<double> sum(sim.wheelCount(), 0.0);
  int n = 0;
  for (const double end = sim.time() + seconds; sim.time() + 0.5 * sim.period() < end; ++n) {
    sim.step();
    for (std::size_t k = 0; k < sum.size(); ++k) sum[k] += sim.wheelStates()[k].forces.force_n.z();
  }
  for (double& s : sum) s /= n;
  return sum;
}
}  // namespace

TEST(Rover, AtRestItsWheelsCarryItsWeightSplitAsItsCentreOfMassSays) {
  vehicle::RoverSimulation sim(hardGround(), read("urdf/rover_4w.urdf"), rover());
  EXPECT_NEAR(sim.mass(), 40.0, 1e-12);
  sim.advanceTo(1.0);  // dropped 5 mm, settled
  const std::vector<double> fz = meanVerticalForces(sim, 0.5);
  const double weight = sim.mass() * 9.81, total = fz[0] + fz[1] + fz[2] + fz[3];
  EXPECT_NEAR(total, weight, 0.01 * weight);
  // Statics: the front axle (x = +0.25 m) carries (x_com - x_rear) / (x_front - x_rear) of the weight.
  const Eigen::Isometry3d base = sim.chassisPose();
  const double x_com = (base.inverse() * sim.centreOfMass()).x();
  EXPECT_NEAR(x_com, 28.0 * 0.04 / 40.0, 1e-9);
  const double front = (x_com + 0.25) / 0.5;
  EXPECT_NEAR((fz[0] + fz[1]) / total, front, 0.02 * front);
  EXPECT_NEAR(fz[0], fz[1], 1e-6 * weight);  // left and right alike
  for (const vehicle::RoverWheelState& w : sim.wheelStates()) {
    EXPECT_GT(w.forces.contacts, 0);
    EXPECT_LT(w.kinematics.linear_velocity.norm(), 1e-4);  // at rest
  }
}

TEST(Rover, DrivenStraightOnHardGroundItDoesNotYawAndRollsAtItsWheelsSpeed) {
  vehicle::RoverSimulation sim(hardGround(), read("urdf/rover_4w.urdf"), rover());
  sim.advanceTo(0.5);
  const double w = 3.0, r = 0.13;
  sim.setWheelSpeeds({w, w, w, w});
  sim.advanceTo(2.5);
  const Eigen::Isometry3d pose = sim.chassisPose();
  const double yaw = std::atan2(pose.linear()(1, 0), pose.linear()(0, 0));
  EXPECT_LT(std::abs(yaw), 1e-9);
  EXPECT_LT(std::abs(pose.translation().y()), 1e-9);
  EXPECT_GT(pose.translation().x(), 0.5 * w * r);  // rolled forward
  // At steady speed on the strip, the rover moves at r w less the strip's creep (within 2 %).
  EXPECT_NEAR(sim.chassisLinearVelocity().x(), w * r, 0.02 * w * r);
  for (const vehicle::RoverWheelState& s : sim.wheelStates()) EXPECT_NEAR(s.spin_rad_s, w, 1e-9);
}

TEST(Rover, BadSetUpsAreRefusedByName) {
  const std::string urdf = read("urdf/rover_4w.urdf");
  const auto refused = [&](const core::SceneConfig& scene, const vehicle::RoverConfig& c,
                           const std::string& says) {
    try {
      vehicle::RoverSimulation sim(scene, urdf, c);
      ADD_FAILURE() << "accepted: " << says;
    } catch (const core::Error& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  vehicle::RoverConfig c = rover();
  c.wheel_links[2] = "wheel_xx";
  refused(hardGround(), c, "'wheel_xx': no such link");
  c = rover();
  c.wheel_links[0] = "base_link";
  refused(hardGround(), c, "'base_link': is the root link");
  c = rover();
  c.initial_x_m = 10.0;
  refused(hardGround(), c, "not over the terrain");
  c = rover();
  c.exchange_period_s = 0.05;  // 500 steps: past the coupling's stability estimate
  refused(hardGround(), c, "exceeds the stability limit");
  c = rover();
  c.payload_xyz_m = {0.1, 0.0};
  refused(hardGround(), c, "rover.payload_xyz_m");
  c = rover();
  c.payload_kg = -1.0;
  refused(hardGround(), c, "rover.payload_kg");
  vehicle::RoverSimulation sim(hardGround(), urdf, rover());
  EXPECT_THROW(sim.setWheelSpeeds({1.0, 1.0}), core::Error);
  EXPECT_THROW(sim.setWheelSpeeds({1.0, 1.0, NAN, 1.0}), core::Error);
}

TEST(Rover, ItsSkidSteerComesFromItsWheelsAndTurnsItTheWayItSays) {
  vehicle::RoverSimulation sim(hardGround(), read("urdf/rover_4w.urdf"), rover());
  const vehicle::SkidSteer drive = vehicle::skidSteerOf(sim);
  EXPECT_NEAR(drive.track_m, 0.5, 1e-12);
  EXPECT_NEAR(drive.radius_m, 0.13, 1e-12);
  EXPECT_EQ(drive.side, (std::vector<int>{1, -1, 1, -1}));
  const std::vector<double> w = drive.wheelSpeeds(0.4, 0.5);  // left (v - w t/2)/r, right (v + w t/2)/r
  EXPECT_NEAR(w[0], (0.4 - 0.125) / 0.13, 1e-12);
  EXPECT_NEAR(w[1], (0.4 + 0.125) / 0.13, 1e-12);
  // Turning on the spot at +0.5 rad/s: it yaws counter-clockwise, slower than commanded (the wheels
  // skid sideways), and stays where it was.
  sim.advanceTo(0.5);
  sim.setWheelSpeeds(drive.wheelSpeeds(0.0, 0.5));
  sim.advanceTo(1.5);
  const Eigen::Matrix3d r = sim.chassisPose().linear();
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  EXPECT_GT(yaw, 0.05);
  EXPECT_LT(yaw, 0.5);
  EXPECT_LT(sim.chassisPose().translation().head<2>().norm(), 0.02);
  for (const vehicle::RoverWheelState& s : sim.wheelStates()) EXPECT_GT(std::abs(s.slip), 0.1);
}

TEST(Rover, OnWongReeceSoilEachWheelIsTheSingleWheelModelAtItsLoadAndSlip) {
  // The rover set down on LETE sand with its wheels turning at 3 rad/s: at its steady speed each
  // wheel's mean sinkage, drawbar pull and torque are those of the one-wheel model (wong_reece_table's)
  // at the wheel's mean load and slip, within 2 %. (The Wong-Reece terrain is the driven wheel's model:
  // every wheel on the soil from the start and driven from the first step, none is pushed past its
  // rolling speed, as one still on the strip would push those on the soil, or shoved while at rest
  // as the chassis pitches into the soil.)
  core::SceneConfig s = hardGround();
  s.terrain.model = "wong_reece";
  s.terrain.rigid.length_m = 1.5;  // the strip up to the soil at x = 0.5
  s.terrain.wong_reece.soil = "lete_sand";
  s.terrain.wong_reece.x_start_m = 0.5;
  s.terrain.wong_reece.length_m = 3.0;
  s.terrain.wong_reece.width_m = 1.2;
  vehicle::RoverConfig c = rover();
  c.exchange_period_s = 1e-3;
  c.initial_x_m = 1.0;
  c.initial_clearance_m = 0.0;  // set down touching
  vehicle::RoverSimulation sim(s, read("urdf/rover_4w.urdf"), c);
  sim.setWheelSpeeds({3.0, 3.0, 3.0, 3.0});
  sim.advanceTo(2.0);
  const std::size_t n = sim.wheelCount();
  std::vector<double> load(n, 0.0), slip(n, 0.0), sinkage(n, 0.0), pull(n, 0.0), torque(n, 0.0);
  int samples = 0;
  for (; samples < 500; ++samples) {
    sim.step();
    for (std::size_t k = 0; k < n; ++k) {
      const vehicle::RoverWheelState& w = sim.wheelStates()[k];
      load[k] += w.forces.force_n.z();
      slip[k] += w.slip;
      sinkage[k] += w.forces.sinkage_m;
      pull[k] += w.forces.gross_traction_n + w.forces.resistance_n;
      torque[k] += -w.forces.torque_nm.dot(w.kinematics.pose.linear().col(1));  // resisting the spin
    }
  }
  const core::WongReeceSoil soil = core::wongReeceSoilPreset("lete_sand");
  for (std::size_t k = 0; k < n; ++k) {
    const double fz = load[k] / samples, sk = slip[k] / samples;
    const double z = core::wongReeceSinkage(soil, 0.13, 0.10, fz, sk);
    const core::WongReeceForces f = core::wongReeceForces(soil, 0.13, 0.10, z, sk);
    SCOPED_TRACE(kWheels[k]);
    EXPECT_GT(sk, 0.0);  // driven
    EXPECT_NEAR(sinkage[k] / samples, z, 0.02 * z);
    EXPECT_NEAR(pull[k] / samples, f.drawbar_pull_n, 0.02 * std::abs(f.drawbar_pull_n) + 0.02 * 0.02 * fz);
    EXPECT_NEAR(torque[k] / samples, f.torque_nm, 0.02 * f.torque_nm);
  }
}

TEST(Rover, TheGrouseredRoverLoadsItsMeshWheelsAndCarriesItsWeight) {
  const io::PackageResolver resolve = [](const std::string& p) {
    return p == "fedem_terramechanics" ? std::string(FEDEM_SOURCE_DIR) : std::string();
  };
  vehicle::RoverSimulation sim(hardGround(), read("urdf/rover_4w_grousered.urdf"), rover(), resolve);
  for (const io::UrdfWheel& w : sim.wheels()) {
    EXPECT_TRUE(w.geometry.from_mesh);
    EXPECT_NEAR(w.geometry.radius_m, 0.13, 1e-6);  // the grouser tips
    EXPECT_NEAR(w.geometry.width_m, 0.121875, 1e-6);
  }
  sim.advanceTo(0.7);  // (a probe behind every rim vertex: a slower rover than the cylinders')
  const std::vector<double> fz = meanVerticalForces(sim, 0.3);
  const double weight = sim.mass() * 9.81, total = fz[0] + fz[1] + fz[2] + fz[3];
  EXPECT_NEAR(total, weight, 0.01 * weight);
  EXPECT_NEAR((fz[0] + fz[1]) / total, (28.0 * 0.04 / 40.0 + 0.25) / 0.5, 0.02 * 0.556);
}

TEST(Rover, TheRockerBogieRoverCarriesItsWeightAsItsLinkageSays) {
  // Six wheels on two rockers (pivots over the chassis's centre of mass, the right one the left's
  // mimic) and two bogies: each side's pivot carries half the chassis, its rocker (centre of mass at
  // 0.10 m) sets the front wheel (0.35 m ahead) against the bogie's pivot (0.15 m behind), the bogie
  // (centre of mass at its pivot) shares equally: 0.3125 of the side on the front wheel, 0.34375 on
  // each other (the URDF's comment). Set down gently: a drop lets the wheels' friction lock loads in.
  vehicle::RoverConfig c;
  c.wheel_links = {"wheel_fl", "wheel_ml", "wheel_rl", "wheel_fr", "wheel_mr", "wheel_rr"};
  c.initial_clearance_m = 0.0005;
  core::SceneConfig s = hardGround();
  vehicle::RoverSimulation sim(s, read("urdf/rover_6w_rocker_bogie.urdf"), c);
  EXPECT_NEAR(sim.mass(), 40.0, 1e-12);
  sim.advanceTo(1.0);
  const std::vector<double> fz = meanVerticalForces(sim, 0.5);
  const double weight = sim.mass() * 9.81;
  double total = 0.0;
  for (double f : fz) total += f;
  EXPECT_NEAR(total, weight, 0.01 * weight);
  const double share[] = {0.3125, 0.34375, 0.34375};
  for (std::size_t k = 0; k < 6; ++k)
    EXPECT_NEAR(fz[k] / (0.5 * total), share[k % 3], 0.02 * share[k % 3]) << k;
  const vehicle::SkidSteer mixer = vehicle::skidSteerOf(sim);
  EXPECT_NEAR(mixer.track_m, 0.6, 1e-9);
  EXPECT_NEAR(mixer.radius_m, 0.1, 1e-12);
  // Driven straight: it keeps its speed and heading, and its chassis level (its centre of mass is
  // above the pivots: the differential holds it; without, it tips back as it starts). Its linkage shifts
  // load between the wheels of a side as they fight on the hard strip (docs/rover.md).
  sim.setWheelSpeeds(mixer.wheelSpeeds(0.3, 0.0));
  double pitch = 0.0;
  while (sim.time() < 4.0) {
    sim.step();
    const Eigen::Matrix3d r = sim.chassisPose().linear();
    pitch = std::max(pitch, std::abs(std::asin(std::clamp(r(2, 0), -1.0, 1.0))));
  }
  EXPECT_LT(pitch, 0.01);
  const Eigen::Isometry3d pose = sim.chassisPose();
  EXPECT_NEAR((pose.linear().transpose() * sim.chassisLinearVelocity()).x(), 0.3, 0.02 * 0.3);
  EXPECT_LT(std::abs(std::atan2(pose.linear()(1, 0), pose.linear()(0, 0))), 1e-3);
  for (const vehicle::RoverWheelState& w : sim.wheelStates())
    EXPECT_GT(w.forces.force_n.z(), 0.1 * weight / 6);
}

TEST(Rover, APayloadMovesItsWeightAndWhereItRests) {
  // 20 kg 0.1 m behind the chassis origin: 60 kg, the centre of mass (28 kg at +0.04, 20 kg at -0.1,
  // the wheels at 0) at -0.01467 m, the front axle's share (x_com + 0.25) / 0.5.
  vehicle::RoverConfig c = rover();
  c.payload_kg = 20.0;
  c.payload_xyz_m = {-0.1, 0.0, 0.05};
  vehicle::RoverSimulation sim(hardGround(), read("urdf/rover_4w.urdf"), c);
  EXPECT_NEAR(sim.mass(), 60.0, 1e-12);
  const double x_com = (sim.chassisPose().inverse() * sim.centreOfMass()).x();
  EXPECT_NEAR(x_com, (28.0 * 0.04 - 20.0 * 0.1) / 60.0, 1e-9);
  sim.advanceTo(1.0);
  const std::vector<double> fz = meanVerticalForces(sim, 0.5);
  const double weight = sim.mass() * 9.81, total = fz[0] + fz[1] + fz[2] + fz[3];
  EXPECT_NEAR(total, weight, 0.01 * weight);
  const double front = (x_com + 0.25) / 0.5;
  EXPECT_NEAR((fz[0] + fz[1]) / total, front, 0.02 * front);
}

TEST(Rover, ATowedLoadIsCarriedByItsWheelsDrawbarPull) {
  // At a steady speed the wheels' summed drawbar pull (the terrain's force along their headings) is
  // the tow (100 N), on hard ground and on Wong-Reece soil, where it costs slip.
  for (const std::string model : {"rigid", "wong_reece"}) {
    core::SceneConfig s = hardGround();
    vehicle::RoverConfig c = rover();
    if (model == "wong_reece") {  // (set down on the soil, driving: the driven wheel's model, as above)
      s.terrain.model = "wong_reece";
      s.terrain.rigid.length_m = 1.5;
      s.terrain.wong_reece.soil = "lete_sand";
      s.terrain.wong_reece.x_start_m = 0.5;
      s.terrain.wong_reece.length_m = 3.0;
      s.terrain.wong_reece.width_m = 1.2;
      c.exchange_period_s = 1e-3;
      c.initial_x_m = 1.0;
      c.initial_clearance_m = 0.0;
    }
    const auto slipUnder = [&](double tow, double& pull) {
      vehicle::RoverSimulation sim(s, read("urdf/rover_4w.urdf"), c);
      sim.setWheelSpeeds({2.0, 2.0, 2.0, 2.0});
      sim.advanceTo(
          0.5);  // moving before it is towed (pulled back from rest, the soil model's slip passes 1)
      sim.setTowForce(tow);
      sim.advanceTo(2.0);
      double slip = 0.0;
      pull = 0.0;
      int n = 0;
      for (; sim.time() < 2.5; ++n) {
        sim.step();
        for (const vehicle::RoverWheelState& w : sim.wheelStates()) {
          pull += core::hubFrame(w.kinematics.pose.linear()).col(0).dot(w.forces.force_n);
          slip += w.slip / 4.0;
        }
      }
      pull /= n;
      return slip / n;
    };
    double free_pull = 0.0, towed_pull = 0.0;
    const double free_slip = slipUnder(0.0, free_pull), towed_slip = slipUnder(100.0, towed_pull);
    EXPECT_NEAR(towed_pull - free_pull, 100.0, 2.0) << model;
    // On the soil the pull costs slip; on the strip the wheels' slip is their probes' creep, which
    // the friction's pull barely moves.
    if (model == "wong_reece") {
      EXPECT_GT(towed_slip, free_slip + 0.05);
    }
  }
  vehicle::RoverSimulation sim(hardGround(), read("urdf/rover_4w.urdf"), rover());
  EXPECT_THROW(sim.setTowForce(NAN), core::Error);
}
