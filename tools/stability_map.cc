// The DEM's stability map: for each (Young's modulus, time step, radius) of a grid, a small pile of
// spheres is thrown onto the floor of a mesh box and run until a fixed time or until a guard trips.
// Each cell is written with the Rayleigh time and the Hertz collision time of its particles, so that a
// chart (scripts/plot_stability_map.py) can lay the outcome over the limits. The time-step check is
// overridden (allow_unstable_time_step) so that the cells past it are run and seen to fail.
//
//   stability_map [--youngs LIST] [--dt LIST] [--radius LIST] [--time S] [--speed V] [--layers N]
//                 [--csv FILE]
// LIST is comma-separated; radius is the smallest radius, the largest being 1.4 times it (the seed's
// 5-7 mm). Writes "youngs_pa,radius_m,dt_s,rayleigh_s,hertz_s,max_dt_s,outcome,fail_time_s,steps,message"
// (outcome: stable, overlap, speed, energy, nonfinite, domain), then "restitution": that of one head-on
// impact of two of the smallest spheres at --speed, which should be the 0.5 asked for (its error says
// how well the step resolves a collision, the step being stable or not). Exit codes: 0 done, 1 bad input.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fedem_terramechanics/core/dem/dem_system.h"
#include "fedem_terramechanics/core/error.h"
#include "tool_args.h"

using namespace fedem_terramechanics::core;

namespace {
// Which guard tripped, from its message.
std::string outcomeOf(const std::string& message) {
  if (message.find("overlap") != std::string::npos) return "overlap";
  if (message.find("non-finite") != std::string::npos) return "nonfinite";
  if (message.find("moves at") != std::string::npos) return "speed";
  if (message.find("kinetic energy") != std::string::npos) return "energy";
  if (message.find("left the domain") != std::string::npos) return "domain";
  return "other";
}

struct Cell {
  double youngs, radius, dt;
};

struct Settings {
  double time_s = 0.03, speed_m_s = 0.8;
  int layers = 4;
};

// Two spheres of the smallest radius head on at `speed` (no gravity, no walls): the coefficient of
// restitution, against the 0.5 asked for: how well the step resolves one collision.
double impactRestitution(const Cell& cell, const Settings& set) {
  DemConfig c;
  c.particle_material = Material{cell.youngs, 0.3, 2400.0};
  c.particle_contact.restitution = 0.5;
  c.particle_contact.friction = 0.5;
  c.gravity_m_s2.setZero();
  c.time_step_s = cell.dt;
  c.skin_m = 0.2 * cell.radius;
  c.impact_speed_m_s = set.speed_m_s;
  c.allow_unstable_time_step = true;
  c.domain_lo = Eigen::Vector3d::Constant(-1.0);
  c.domain_hi = Eigen::Vector3d::Constant(1.0);
  c.guards.max_overlap_fraction = 1.0;
  DemSystem dem(c);
  const double r = cell.radius, v = 0.5 * set.speed_m_s;
  dem.particles().add(Eigen::Vector3d(-r - 1e-9, 0, 0), r, 2400.0);
  dem.particles().add(Eigen::Vector3d(r + 1e-9, 0, 0), r, 2400.0);
  dem.particles().velocity[0] = Eigen::Vector3d(v, 0, 0);
  dem.particles().velocity[1] = Eigen::Vector3d(-v, 0, 0);
  try {
    for (int k = 0; k < 1000000; ++k) {
      dem.step();
      const Particles& p = dem.particles();
      const double gap = (p.position[1] - p.position[0]).norm() - 2.0 * r;
      if (gap > 0.0 && p.velocity[1].x() - p.velocity[0].x() >= 0.0) break;  // apart and separating
    }
  } catch (const SimulationError&) {
    return NAN;  // diverged: no answer
  }
  const Particles& p = dem.particles();
  return (p.velocity[1].x() - p.velocity[0].x()) / set.speed_m_s;
}

// A lattice of 5 x 5 x layers spheres (radii r..1.4 r) moving down at `speed` onto the floor of a box.
std::string runCell(const Cell& cell, const Settings& set, DemTimeScales& scales, double& fail_time,
                    std::int64_t& steps, std::string& message) {
  const double r_max = 1.4 * cell.radius, pitch = 2.0 * r_max + 0.2 * cell.radius;
  const int nxy = 5;
  const double side = nxy * pitch, height = (set.layers + 2) * pitch + set.speed_m_s * set.time_s;
  DemConfig c;
  c.particle_material = Material{cell.youngs, 0.3, 2400.0};
  c.particle_contact.friction = 0.5;
  c.particle_contact.restitution = 0.5;
  c.time_step_s = cell.dt;
  c.skin_m = 0.2 * cell.radius;
  c.impact_speed_m_s = set.speed_m_s;
  c.allow_unstable_time_step = true;
  c.domain_lo = Eigen::Vector3d::Constant(-side);
  c.domain_hi = Eigen::Vector3d(2 * side, 2 * side, 3 * height);
  c.guards.checkpoint_interval_steps = 100000000;  // (only the outcome matters here)
  DemSystem dem(c);
  ContactPairParams wall;
  wall.friction = 0.3;
  wall.restitution = 0.5;
  dem.addSurface(std::make_shared<MeshSurface>("box", makeOpenBoxMesh({0, 0, 0}, {side, side, height}, 4), 0),
                 c.particle_material, wall);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> r(cell.radius, r_max), jitter(-0.05, 0.05);
  for (int z = 0; z < set.layers; ++z)
    for (int y = 0; y < nxy; ++y)
      for (int x = 0; x < nxy; ++x) {
        dem.particles().add(Eigen::Vector3d((x + 0.5) * pitch, (y + 0.5) * pitch, (z + 1.0) * pitch), r(rng),
                            2400.0);
        // One draw after another: a call's arguments are evaluated in an order each compiler chooses.
        const double jz = jitter(rng), jy = jitter(rng), jx = jitter(rng);
        dem.particles().velocity.back() = set.speed_m_s * Eigen::Vector3d(jx, jy, -1.0 + jz);
      }
  scales = dem.timeScales();
  const std::int64_t n_steps = std::int64_t(std::ceil(set.time_s / cell.dt));
  try {
    for (steps = 0; steps < n_steps; ++steps) dem.step();
  } catch (const SimulationError& e) {
    message = e.what();
    fail_time = double(steps + 1) * cell.dt;  // (the state is back at its last checkpoint)
    return outcomeOf(message);
  }
  return "stable";
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<double> youngs{1e6, 1e7, 1e8, 1e9, 1e10, 7.5e10}, dts{1e-7, 3e-7, 1e-6, 3e-6, 1e-5, 3e-5, 1e-4},
      radii{0.005};
  Settings set;
  std::string csv;
  CLI::App app{"The DEM stability map: which (Young's modulus, time step) pairs stay stable.",
               "stability_map"};
  const CLI::Validator pos = fedem_terramechanics::tools::positive();
  app.add_option("--youngs", youngs, "Young's moduli, comma-separated [Pa]")->delimiter(',')->check(pos);
  app.add_option("--dt", dts, "time steps, comma-separated [s]")->delimiter(',')->check(pos);
  app.add_option("--radius", radii, "sphere radii, comma-separated [m]")->delimiter(',')->check(pos);
  app.add_option("--time", set.time_s, "simulated time per cell [s]")->check(pos);
  app.add_option("--speed", set.speed_m_s, "impact speed [m/s]")->check(pos);
  app.add_option("--layers", set.layers, "sphere layers")->check(pos);
  app.add_option("--csv", csv, "write the map as CSV");
  FEDEM_PARSE_ARGS(app, argc, argv);
  try {
    if (set.layers < 1 || set.layers > 50) throw Error("--layers: must be 1..50");
    if (set.time_s > 10.0) throw Error("--time: at most 10 s");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stability_map: %s\n", e.what());
    return 1;
  }
  std::ofstream out;
  if (!csv.empty()) {
    out.open(csv);
    if (!out) {
      std::fprintf(stderr, "stability_map: cannot write %s\n", csv.c_str());
      return 1;
    }
    out << "youngs_pa,radius_m,dt_s,rayleigh_s,hertz_s,max_dt_s,outcome,fail_time_s,steps,message,"
           "restitution\n";
  }
  std::printf("%10s %9s %9s %11s %11s %11s %10s %13s %8s\n", "E [Pa]", "r [m]", "dt [s]", "t_R [s]",
              "t_H [s]", "max dt [s]", "outcome", "failed at [s]", "e (0.5)");
  for (double r : radii)
    for (double e : youngs)
      for (double dt : dts) {
        DemTimeScales ts;
        double fail_time = NAN;
        std::int64_t steps = 0;
        std::string message;
        std::string outcome;
        try {
          outcome = runCell({e, r, dt}, set, ts, fail_time, steps, message);
        } catch (const Error& err) {  // a configuration the engine refuses outright
          outcome = "refused";
          message = err.what();
        }
        const double restitution = outcome == "refused" ? NAN : impactRestitution({e, r, dt}, set);
        std::printf("%10.3g %9.3g %9.3g %11.3g %11.3g %11.3g %10s %13.3g %8.3f\n", e, r, dt, ts.rayleigh_s,
                    ts.hertz_s, ts.max_time_step_s, outcome.c_str(), fail_time, restitution);
        std::fflush(stdout);
        if (out) {
          for (char& ch : message)
            if (ch == ',' || ch == '\n') ch = ';';
          out << e << ',' << r << ',' << dt << ',' << ts.rayleigh_s << ',' << ts.hertz_s << ','
              << ts.max_time_step_s << ',' << outcome << ',' << fail_time << ',' << steps << ",\"" << message
              << "\"," << restitution << "\n";
        }
      }
  return 0;
}
