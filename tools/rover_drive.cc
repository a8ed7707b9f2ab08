// rover_drive: a rover on a scene's terrain without ROS: set down, left to settle, then driven at a
// body twist through its skid-steer mixer. Every --sample-period of simulated time a row of the
// chassis's pose and speed and each wheel's load, slip, sinkage, contacts and drawbar pull, with the
// terrain's moving particles and the wall time so far; at the end what the wheels carried at rest
// (their mean over the second half of the settling) against the weight and what the run cost.
//
//   rover_drive --config SCENE.yaml --urdf ROVER.urdf [--speed V] [--yaw-rate W] [--settle S]
//               [--seconds S] [--sample-period S] [--payload KG] [--initial-x X] [--tow N]
//               [--threads N] [--csv FILE]
// The scene's `rover` section names the wheels, the start and the coupling period; --payload and
// --initial-x replace its payload_kg (at its payload_xyz_m) and initial_x_m. --tow pulls the chassis
// back (against its heading) with a constant force once it drives: a drawbar load. Exit codes: 0 done,
// 1 bad input, 2 the run diverged (the rows up to there are written).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "fedem_terramechanics/core/dem/dem_system.h"
#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/core/read_file.h"
#include "fedem_terramechanics/core/rig/wheel.h"
#include "fedem_terramechanics/core/terrain/terrain_body.h"
#include "fedem_terramechanics/io/scene_yaml.h"
#include "fedem_terramechanics/vehicle/rover_scene.h"
#include "fedem_terramechanics/vehicle/rover_simulation.h"
#include "fedem_terramechanics/vehicle/skid_steer.h"
#include "tool_args.h"

namespace fedem = fedem_terramechanics;

namespace {
struct Options {
  std::string config, urdf, csv;
  double speed = 0.2, yaw_rate = 0.0, settle = 0.5, seconds = 1.5, sample = 0.01, payload = -1.0,
         initial_x = NAN, tow = 0.0;
  int threads = 0;
};

std::string header(const fedem::vehicle::RoverSimulation& sim) {
  std::string h = "time_s,x_m,y_m,z_m,yaw_rad,vx_m_s";
  for (const std::string& w : sim.wheelLinks())
    h += "," + w + "_fz_n," + w + "_slip," + w + "_sinkage_m," + w + "_contacts," + w + "_drawbar_pull_n";
  return h + ",moving_particles,wall_s";
}

std::string row(const fedem::vehicle::RoverSimulation& sim, double wall) {
  const Eigen::Isometry3d p = sim.chassisPose();
  std::ostringstream s;
  s.precision(9);
  s << sim.time() << "," << p.translation().x() << "," << p.translation().y() << "," << p.translation().z()
    << "," << std::atan2(p.linear()(1, 0), p.linear()(0, 0)) << ","
    << (p.linear().transpose() * sim.chassisLinearVelocity()).x();
  for (const fedem::vehicle::RoverWheelState& w : sim.wheelStates()) {
    // (the drawbar pull: the terrain's force along the wheel's heading, its hub frame's x)
    const double pull = fedem::core::hubFrame(w.kinematics.pose.linear()).col(0).dot(w.forces.force_n);
    s << "," << w.forces.force_n.z() << "," << w.slip << "," << w.forces.sinkage_m << "," << w.forces.contacts
      << "," << pull;
  }
  s << "," << sim.localTerrain()->movingParticles() << "," << wall;  // (this tool's terrain is local)
  return s.str();
}

int drive(const Options& o) {
  fedem::vehicle::RoverScene rs = fedem::vehicle::loadRoverSceneFile(o.config);
  fedem::io::resolveDataPaths(rs.scene, &fedem::io::packagePathFromEnvironment);
  const std::string urdf = fedem::core::readRegularFile(o.urdf, "--urdf file");
  fedem::core::DemSystem::setThreads(o.threads);
  if (o.payload >= 0.0) rs.rover.payload_kg = o.payload;
  if (std::isfinite(o.initial_x)) rs.rover.initial_x_m = o.initial_x;
  fedem::vehicle::RoverSimulation sim(rs.scene, urdf, rs.rover);
  const fedem::vehicle::SkidSteer mixer = fedem::vehicle::skidSteerOf(sim);
  std::ostringstream out;
  out << header(sim) << "\n";
  const auto t0 = std::chrono::steady_clock::now();
  const auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  double next = 0.0, carried = 0.0, rest_wall = 0.0;
  int rest_samples = 0, code = fedem::tools::kExitDone;
  try {
    while (sim.time() + 0.5 * sim.period() < o.seconds) {
      if (sim.time() + 0.5 * sim.period() >= o.settle) {
        sim.setWheelSpeeds(mixer.wheelSpeeds(o.speed, o.yaw_rate));
        sim.setTowForce(o.tow);
      }
      sim.step();
      if (sim.time() > 0.5 * o.settle && sim.time() <= o.settle) {
        for (const auto& w : sim.wheelStates()) carried += w.forces.force_n.z();
        ++rest_samples;
        rest_wall = wall();
      }
      if (sim.time() + 0.5 * sim.period() >= next) {
        out << row(sim, wall()) << "\n";
        next += o.sample;
      }
    }
  } catch (const fedem::core::SimulationError& e) {
    std::fprintf(stderr, "rover_drive: the run stopped: %s\n", e.what());
    code = fedem::tools::kExitDiverged;
  }
  std::printf("rover_drive: %s, %.2f kg on %zu wheels, %s, coupled every %g s\n", sim.rootLink().c_str(),
              sim.mass(), sim.wheelCount(), sim.terrainDescription().c_str(), sim.period());
  if (rest_samples > 0)
    std::printf("rover_drive: at rest (the second half of settling) the wheels carried %.4f of its weight\n",
                carried / rest_samples / (sim.mass() * fedem::core::kGravity_m_s2));
  std::printf("rover_drive: %.3f s simulated in %.1f s wall (settling %.1f s); x = %.4f m\n", sim.time(),
              wall(), rest_wall, sim.chassisPose().translation().x());
  if (!o.csv.empty()) {
    std::ofstream f(o.csv);
    if (!(f << out.str())) throw fedem::core::Error("cannot write '" + o.csv + "'");
  } else {
    std::fputs(out.str().c_str(), stdout);
  }
  return code;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Drives a rover on a scene's terrain without ROS and writes what its wheels do.",
               "rover_drive"};
  Options o;
  app.add_option("--config", o.config, "the scene, with its rover section; needed");
  app.add_option("--urdf", o.urdf, "the rover; needed");
  app.add_option("--speed", o.speed, "forward speed once settled [m/s]")->check(CLI::Range(-5.0, 5.0));
  app.add_option("--yaw-rate", o.yaw_rate, "yaw rate once settled [rad/s]")->check(CLI::Range(-10.0, 10.0));
  app.add_option("--settle", o.settle, "time at rest before driving [s]")->check(CLI::Range(0.0, 100.0));
  app.add_option("--seconds", o.seconds, "simulated time in all [s]")->check(CLI::Range(0.0, 1000.0));
  app.add_option("--sample-period", o.sample, "between rows [s]")->check(CLI::Range(1e-6, 10.0));
  app.add_option("--payload", o.payload, "the chassis's payload instead of rover.payload_kg [kg]")
      ->check(CLI::Range(0.0, 1e5));
  app.add_option("--tow", o.tow, "a drawbar load on the chassis once it drives [N]")
      ->check(CLI::Range(0.0, 1e6));
  app.add_option("--initial-x", o.initial_x, "the chassis's start instead of rover.initial_x_m [m]")
      ->check(CLI::Range(-1e4, 1e4));
  app.add_option("--threads", o.threads, "threads of the terrain's engine (0: OpenMP's choice)")
      ->check(CLI::Range(0, 4096));
  app.add_option("--csv", o.csv, "write the rows to this file instead of standard output");
  FEDEM_PARSE_ARGS(app, argc, argv);
  try {
    if (o.config.empty() || o.urdf.empty()) throw fedem::core::Error("--config and --urdf are needed");
    return drive(o);
  } catch (const fedem::core::Error& e) {
    std::fprintf(stderr, "rover_drive: %s\n", e.what());
    return fedem::tools::kExitBadInput;
  }
}
