// Calibration of the sand: the lifted-gate (column collapse) angle of repose of the DEM spheres.
//
// A column of sand (hierarchical generation, consolidated behind a gate) stands at the back of a long
// channel; the gate is lifted at gate speed and the sand runs out onto the rough floor. When it is at
// rest, the slope of its free surface (least squares over the part between 15 % and 85 % of the heap's
// height, from the column tops binned one diameter wide) is the angle of repose. The channel's side walls
// are frictionless so that the heap is a plane-strain one; an end wall stops spheres that roll away.
//
//   angle_of_repose [--friction MU] [--rolling-friction MU_R] [--rolling-model
//   constant_torque|elastic_plastic]
//                   [--rolling-damping ETA] [--youngs PA] [--restitution E]
//                   [--column W H] [--depth D] [--dt S] [--max-time S] [--seed N] [--csv FILE]
// Prints the angle; --csv appends
// "friction,rolling_friction,angle_deg,spheres,runout_m,steady,rolling_model".
// Exit codes: 0 done, 1 bad input, 2 diverged.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fedem_terramechanics/core/bed/bed_generation.h"
#include "fedem_terramechanics/core/bed/consolidation.h"
#include "fedem_terramechanics/core/dem/dem_system.h"
#include "tool_args.h"

using namespace fedem_terramechanics::core;

namespace {
// A flat mesh held still at `offset`, turned by `rotation`.
std::shared_ptr<MeshSurface> placed(const std::string& name, TriangleMesh mesh, const Eigen::Vector3d& offset,
                                    const Eigen::AngleAxisd& rotation) {
  auto s = std::make_shared<MeshSurface>(name, std::move(mesh), 1);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translate(offset);
  pose.rotate(rotation);
  s->setMotion(pose, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  return s;
}
// A wall normal to y at y, spanning x0..x1 and 0..z1: the xy rectangle turned (x, y, 0) -> (x, 0, y).
std::shared_ptr<MeshSurface> sideWall(const std::string& name, double x0, double x1, double z1, double y) {
  return placed(name, makeRectangleMesh(x0, x1, 0.0, z1, 0.0, 16, 4), Eigen::Vector3d(0.0, y, 0.0),
                Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
}
// A wall normal to x at x, spanning y0..y1 and 0..z1: the xy rectangle turned (x, y, 0) -> (0, y, x).
std::shared_ptr<MeshSurface> endWall(const std::string& name, double x, double y0, double y1, double z1) {
  return placed(name, makeRectangleMesh(0.0, z1, y0, y1, 0.0, 4, 4), Eigen::Vector3d(x, 0.0, 0.0),
                Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()));
}
}  // namespace

int main(int argc, char** argv) {
  double mu = 0.5, mu_r = 0.1, youngs = 1e8, restitution = 0.3, width = 0.1, height = 0.2, depth = 0.06;
  double dt = 1.5e-5, max_time = 3.0, gate_speed = 0.5;
  unsigned seed = 1;
  std::string csv;
  ContactPairParams rolling;  // the model and its damping
  CLI::App app{"The lifted-gate angle of repose of the DEM sand.", "angle_of_repose"};
  app.add_option("--friction", mu, "sand-sand friction")->check(fedem_terramechanics::tools::number());
  app.add_option("--rolling-friction", mu_r, "sand-sand rolling friction")
      ->check(fedem_terramechanics::tools::number());
  std::string rolling_model = rollingModelName(rolling.rolling_model);
  app.add_option("--rolling-model", rolling_model, "constant_torque | elastic_plastic");
  app.add_option("--rolling-damping", rolling.rolling_damping_ratio, "rolling damping ratio")
      ->check(fedem_terramechanics::tools::number());
  app.add_option("--youngs", youngs, "Young's modulus [Pa]")->check(fedem_terramechanics::tools::number());
  app.add_option("--restitution", restitution, "restitution")->check(fedem_terramechanics::tools::number());
  std::vector<double> column;
  app.add_option("--column", column, "column width and height W H [m]")->expected(2);
  app.add_option("--depth", depth, "channel depth [m]")->check(fedem_terramechanics::tools::number());
  app.add_option("--dt", dt, "time step [s]")->check(fedem_terramechanics::tools::number());
  app.add_option("--max-time", max_time, "longest run [s]")->check(fedem_terramechanics::tools::number());
  app.add_option("--seed", seed, "random seed")->check(fedem_terramechanics::tools::number());
  app.add_option("--csv", csv, "append a result row to this CSV");
  FEDEM_PARSE_ARGS(app, argc, argv);
  if (column.size() == 2) width = column[0], height = column[1];
  try {
    rolling.rolling_model = rollingModelFromName(rolling_model);
    if (!(width > 0 && height > 0 && depth > 0 && max_time > 0))
      throw Error("--column, --depth and --max-time must be positive");

    DemConfig dem;
    dem.particle_material = Material{youngs, 0.3, 2400.0};
    dem.particle_contact.friction = mu;
    dem.particle_contact.rolling_friction = mu_r;
    dem.particle_contact.rolling_model = rolling.rolling_model;
    dem.particle_contact.rolling_damping_ratio = rolling.rolling_damping_ratio;
    dem.particle_contact.restitution = restitution;
    dem.time_step_s = dt;
    const double length = width + 6.0 * height;  // room for the run-out of a 10-degree heap
    dem.domain_lo = Eigen::Vector3d(-0.05, -0.05, -0.05);
    dem.domain_hi = Eigen::Vector3d(length + 0.1, depth + 0.05, 2.0 * height + 0.1);
    DemSystem sys(dem);
    ContactPairParams floor_contact = dem.particle_contact;  // a floor as rough as the sand
    ContactPairParams smooth = dem.particle_contact;
    smooth.friction = 0.0;
    smooth.rolling_friction = 0.0;
    const Material wall{7.5e10, 0.3, 2400.0};
    sys.addSurface(
        std::make_shared<MeshSurface>("floor", makeRectangleMesh(0.0, length, 0.0, depth, 0.0, 64, 4), 1),
        wall, floor_contact);
    sys.addSurface(sideWall("side_front", 0.0, length, 2.0 * height, 0.0), wall, smooth);
    sys.addSurface(sideWall("side_back", 0.0, length, 2.0 * height, depth), wall, smooth);
    sys.addSurface(endWall("back", 0.0, 0.0, depth, 2.0 * height), wall, smooth);
    sys.addSurface(endWall("end", length, 0.0, depth, 2.0 * height), wall, smooth);  // stops rolling strays
    const int gate = sys.addSurface(endWall("gate", width, 0.0, depth, 2.0 * height), wall, smooth);

    BedGenerationConfig gen;
    gen.box_lo = Eigen::Vector3d(0.0, 0.0, 0.0);
    gen.box_hi = Eigen::Vector3d(width, depth, height);
    gen.seed = seed;
    const GeneratedBed bed = generateBed("hierarchical", gen);
    for (const auto& s : bed.spheres) sys.particles().add(s.position_m, s.radius_m, 2400.0);
    ConsolidationConfig cons;
    cons.max_time_s = 1.0;
    const ConsolidationResult settled = consolidate(sys, cons, {});
    std::fprintf(stderr, "angle_of_repose: %zu spheres settled behind the gate (%s after %.2f s)\n",
                 sys.particles().size(), settled.steady ? "steady" : "not steady", settled.time_s);

    // Lift the gate and let the sand run out until it is at rest.
    MeshSurface& g = *sys.surface(gate).surface;
    const Eigen::Isometry3d gate0 = g.pose();
    const double t0 = sys.time();
    double ke_peak = 0.0, ke = 0.0;
    bool steady = false;
    const int check = std::max(1, int(0.01 / dt));
    for (long step = 0; sys.time() - t0 < max_time; ++step) {
      const double t = sys.time() - t0;
      Eigen::Isometry3d pose = gate0;
      const double lift = std::min(gate_speed * t, 2.5 * height);
      pose.pretranslate(Eigen::Vector3d(0.0, 0.0, lift));
      g.setMotion(pose, Eigen::Vector3d(0.0, 0.0, lift < 2.5 * height ? gate_speed : 0.0),
                  Eigen::Vector3d::Zero());
      sys.step();
      if (step % check == 0) {
        ke = sys.particles().kineticEnergy();
        ke_peak = std::max(ke_peak, ke);
        if (t > 0.3 && ke < 1e-4 * ke_peak) {
          steady = true;
          break;
        }
      }
    }
    // The free surface: column tops in bins one diameter wide.
    const Particles& p = sys.particles();
    double r_max = 0.0;
    for (double r : p.radius) r_max = std::max(r_max, r);
    const double bin = 2.0 * r_max;
    const int nb = int(length / bin) + 1;
    std::vector<double> top(nb, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const int b = std::min(nb - 1, std::max(0, int(p.position[i].x() / bin)));
      top[b] = std::max(top[b], p.position[i].z() + p.radius[i]);
    }
    double h_max = 0.0, runout = 0.0;
    for (int b = 0; b < nb; ++b) {
      h_max = std::max(h_max, top[b]);
      if (top[b] > 0.0) runout = (b + 1) * bin;
    }
    double sx = 0, sz = 0, sxx = 0, sxz = 0;
    int n = 0;
    for (int b = 0; b < nb; ++b) {
      if (top[b] < 0.15 * h_max || top[b] > 0.85 * h_max) continue;
      const double x = (b + 0.5) * bin;
      sx += x, sz += top[b], sxx += x * x, sxz += x * top[b];
      ++n;
    }
    if (n < 3) throw Error("the heap's slope spans fewer than 3 bins: use a taller column");
    const double slope = (n * sxz - sx * sz) / (n * sxx - sx * sx);
    const double angle = std::atan(-slope) * 180.0 / M_PI;
    std::printf(
        "angle of repose %.1f deg (friction %.2f, rolling friction %.2f %s, %zu spheres, run-out %.3f m, %s, "
        "kinetic energy %.1e of its peak)\n",
        angle, mu, mu_r, rollingModelName(rolling.rolling_model), p.size(), runout,
        steady ? "at rest" : "NOT at rest at max-time", ke / std::max(ke_peak, 1e-300));
    if (!csv.empty()) {
      std::FILE* f = std::fopen(csv.c_str(), "a");
      if (!f) throw Error("cannot append to " + csv);
      std::fprintf(f, "%g,%g,%.3f,%zu,%.4f,%d,%s\n", mu, mu_r, angle, p.size(), runout, steady ? 1 : 0,
                   rollingModelName(rolling.rolling_model));
      std::fclose(f);
    }
    return 0;
  } catch (const SimulationError& e) {
    std::fprintf(stderr, "angle_of_repose: diverged: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "angle_of_repose: %s\n", e.what());
    return 1;
  }
}
