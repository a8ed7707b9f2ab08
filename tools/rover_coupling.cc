// rover_coupling: where the coupling of a rover's multibody dynamics to the terrain stops being
// stable. For each exchange period of a list, the rover (e.g. urdf/rover_4w.urdf) is dropped
// onto the scene's ground where its rover section puts it and left at rest; a period is stable when
// the rover comes to rest carrying its weight, unstable when the run diverges (a guard trips) or the
// chassis still bounces. Each row gives the coupling's stability estimate beside it (the period the
// rover refuses to run past).
//
//   rover_coupling --config SCENE.yaml --urdf ROVER.urdf [--wheels LIST] [--periods LIST]
//                  [--seconds S] [--csv FILE]
// Writes "period_s,steps,estimate_s,outcome,max_vz_m_s,load_ratio,message" (outcome: settled,
// bouncing, diverged). Exit codes: 0 done, 1 bad input.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/core/read_file.h"
#include "fedem_terramechanics/core/terrain/terrain_body.h"
#include "fedem_terramechanics/io/scene_yaml.h"
#include "fedem_terramechanics/vehicle/rover_scene.h"
#include "fedem_terramechanics/vehicle/rover_simulation.h"
#include "tool_args.h"

namespace fedem = fedem_terramechanics;

namespace {
struct Row {
  double period = 0.0, estimate = 0.0, max_vz = 0.0, load_ratio = 0.0;
  int steps = 0;
  std::string outcome, message;
};

// The rover at rest for `seconds` at one coupling period; the last quarter second is judged.
Row runAtRest(const fedem::core::SceneConfig& scene, const std::string& urdf,
              fedem::vehicle::RoverConfig rover, double period, double seconds) {
  Row row;
  row.period = period;
  rover.exchange_period_s = period;
  fedem::core::SceneConfig s = scene;
  s.integrator.allow_unstable_time_step = true;  // past the estimate too: that is what is measured
  fedem::vehicle::RoverSimulation sim(s, urdf, rover);
  row.estimate = sim.stablePeriod();
  row.steps = int(std::lround(period / s.integrator.time_step_s));
  double load = 0.0;
  int n = 0;
  try {
    while (sim.time() + 0.5 * period < seconds) {
      sim.step();
      if (sim.time() < seconds - 0.25) continue;
      row.max_vz = std::max(row.max_vz, std::abs(sim.chassisLinearVelocity().z()));
      for (const auto& w : sim.wheelStates()) load += w.forces.force_n.z();
      ++n;
    }
  } catch (const fedem::core::SimulationError& e) {
    row.outcome = "diverged";
    row.message = e.what();
    return row;
  }
  row.load_ratio = n ? load / n / (sim.mass() * fedem::core::kGravity_m_s2) : 0.0;
  const bool rests = row.max_vz < 1e-3 && std::abs(row.load_ratio - 1.0) < 0.01;
  row.outcome = rests ? "settled" : "bouncing";
  return row;
}
}  // namespace

int main(int argc, char** argv) {
  namespace tools = fedem::tools;
  CLI::App app{"Finds the longest stable coupling period of a rover on a scene's ground.", "rover_coupling"};
  std::string config, urdf_path;
  std::string wheels, periods = "1e-4,2e-4,5e-4,1e-3,2e-3,5e-3", csv;
  double seconds = 1.5;
  app.add_option("--config", config, "the scene (terrain, integrator, guards); needed");
  app.add_option("--urdf", urdf_path, "the rover; needed");
  app.add_option("--wheels", wheels,
                 "its wheel links, comma-separated (default: the scene's rover.wheel_links)");
  app.add_option("--periods", periods, "the coupling periods to try [s], comma-separated");
  app.add_option("--seconds", seconds, "how long each run lasts [s]")->check(CLI::Range(0.5, 100.0));
  app.add_option("--csv", csv, "also write the rows to this file");
  FEDEM_PARSE_ARGS(app, argc, argv);
  std::vector<double> list;
  std::vector<Row> rows;
  try {
    for (const std::string& p : tools::splitList(periods))
      list.push_back(
          tools::parseNumber("--periods", p, "a positive period", [](double v) { return v > 0.0; }));
    if (config.empty() || urdf_path.empty()) throw fedem::core::Error("--config and --urdf are needed");
    fedem::vehicle::RoverScene rs = fedem::vehicle::loadRoverSceneFile(config);
    fedem::io::resolveDataPaths(rs.scene, &fedem::io::packagePathFromEnvironment);
    const std::string urdf = fedem::core::readRegularFile(urdf_path, "--urdf file");
    if (!wheels.empty()) rs.rover.wheel_links = tools::splitList(wheels);
    for (double p : list) rows.push_back(runAtRest(rs.scene, urdf, rs.rover, p, seconds));
  } catch (const fedem::core::Error& e) {
    std::fprintf(stderr, "rover_coupling: %s\n", e.what());
    return tools::kExitBadInput;
  }
  std::ostringstream out;
  out << "period_s,steps,estimate_s,outcome,max_vz_m_s,load_ratio,message\n";
  for (const Row& r : rows)
    out << r.period << "," << r.steps << "," << r.estimate << "," << r.outcome << "," << r.max_vz << ","
        << r.load_ratio << ",\"" << r.message << "\"\n";
  std::fputs(out.str().c_str(), stdout);
  if (!csv.empty()) {
    std::ofstream f(csv);
    if (!(f << out.str())) {
      std::fprintf(stderr, "rover_coupling: cannot write '%s'\n", csv.c_str());
      return tools::kExitBadInput;
    }
  }
  return tools::kExitDone;
}
