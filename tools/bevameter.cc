// The virtual bevameter: plate-sinkage and shear-ring tests on a scene's consolidated DEM bed, and the
// Bekker and Janosi-Hanamoto parameters fitted to them (core/lab/bevameter.h), written as the
// terrain.wong_reece section that calibrates the semi-empirical model to this sand.
//
//   bevameter --config SCENE [--bed FILE] [--out DIR] [--at X,Y] [--region-half M]
//             [--plates B1,B2,...] [--plate-length L] [--plate-speed V] [--max-sinkage Z] [--max-pressure P]
//             [--min-sinkage Z]
//             [--pressures P1,P2,...] [--ring annular|square] [--ring-radii RI,RO] [--grousers N]
//             [--ring-side A] [--ring-depth D] [--shear-distance J] [--shear-speed V] [--settle S]
//   bevameter --config SCENE --refit DIR [--out DIR2] [--min-sinkage Z]
//             (fits the curves a run wrote in DIR again, without running anything)
// Writes DIR/plate_sinkage.csv (width_m,sinkage_m,pressure_pa), DIR/shear.csv
// (normal_pressure_pa,displacement_m,shear_stress_pa,normal_stress_pa) and DIR/wong_reece_fit.yaml, and
// prints the fit. Every test starts from the bed as consolidated. Exit codes: 0 done, 1 bad input or a
// fit that has no answer, 2 a test that diverged.
#include "fedem_terramechanics/core/lab/bevameter.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "fedem_terramechanics/core/terrain/dem_terrain.h"
#include "fedem_terramechanics/core/terrain/wong_reece.h"
#include "fedem_terramechanics/io/data_paths.h"
#include "fedem_terramechanics/io/scene_yaml.h"
#include "fedem_terramechanics/io/urdf_wheel.h"
#include "tool_args.h"

using namespace fedem_terramechanics;
using namespace fedem_terramechanics::core;

namespace {
struct Args {
  std::string config, bed, out, refit;  // out: default <data directory>/bevameter
  std::vector<double> plates{0.05, 0.1}, pressures{10e3, 25e3, 50e3}, at;
  PlateTestConfig plate;
  ShearTestConfig shear;
  double region_half = 0.2, min_sinkage = 0.003;
};

// The options into `a`; the checks that need several of them follow in finish().
void addOptions(CLI::App& app, Args& a, std::string& ring, std::vector<double>& radii) {
  a.plate.max_sinkage_m = 0.03;
  a.shear.wall_depth_m = 0.02;
  const CLI::Validator pos = fedem_terramechanics::tools::positive();
  app.add_option("--config", a.config, "scene with terrain.model: dem (required)");
  app.add_option("--bed", a.bed, "bed file instead of the scene's terrain.dem.bed_file");
  app.add_option("--out", a.out, "output folder");
  app.add_option("--at", a.at, "test site X,Y [m]")->delimiter(',');
  app.add_option("--region-half", a.region_half, "half-width of the moving sand around a test [m]")
      ->check(pos);
  app.add_option("--plates", a.plates, "plate widths, comma-separated [m]")->delimiter(',')->check(pos);
  app.add_option("--plate-length", a.plate.length_m, "plate length [m]")->check(pos);
  app.add_option("--plate-speed", a.plate.speed_m_s, "plate sinking speed [m/s]")->check(pos);
  app.add_option("--max-sinkage", a.plate.max_sinkage_m, "deepest plate sinkage [m]")->check(pos);
  app.add_option("--max-pressure", a.plate.max_pressure_pa, "highest plate pressure [Pa]")->check(pos);
  app.add_option("--min-sinkage", a.min_sinkage, "shallowest sinkage fitted [m]")->check(pos);
  app.add_option("--pressures", a.pressures, "shear normal pressures, comma-separated [Pa]")
      ->delimiter(',')
      ->check(pos);
  app.add_option("--ring", ring, "shear ring shape (annulus | square)");
  app.add_option("--ring-side", a.shear.side_m, "square ring side [m]")->check(pos);
  app.add_option("--ring-radii", radii, "annulus radii RI,RO [m]")->delimiter(',')->check(pos);
  app.add_option("--grousers", a.shear.grousers, "shear ring blades")
      ->check(fedem_terramechanics::tools::wholePositive());
  app.add_option("--ring-depth", a.shear.wall_depth_m, "blade depth [m]")->check(pos);
  app.add_option("--shear-distance", a.shear.shear_distance_m, "shear travel [m]")->check(pos);
  app.add_option("--shear-speed", a.shear.shear_speed_m_s, "shear speed [m/s]")->check(pos);
  app.add_option("--settle", a.shear.settle_s, "settling before shearing [s]")->check(pos);
  app.add_option("--refit", a.refit, "refit the curves of this folder (no simulation)");
}

void finish(const CLI::App& app, Args& a, const std::string& ring, const std::vector<double>& radii) {
  const bool out_given = app.count("--out") > 0;
  if (!ring.empty()) a.shear.ring = shearRingFromName(ring, "--ring");
  if (!radii.empty()) {
    if (radii.size() != 2) throw Error("--ring-radii needs two radii, RI,RO");
    a.shear.inner_radius_m = radii[0];
    a.shear.outer_radius_m = radii[1];
  }
  if (!a.refit.empty() && !out_given) a.out = a.refit;
  if (a.config.empty()) throw Error("--config SCENE is required (a scene with terrain.model: dem)");
  if (!a.at.empty() && a.at.size() != 2) throw Error("--at needs two numbers, X,Y");
  ValidationReport r;
  for (double b : a.plates) {
    PlateTestConfig p = a.plate;
    p.width_m = b;
    p.validate("--plates " + std::to_string(b), r);
  }
  for (double s : a.pressures) {
    ShearTestConfig c = a.shear;
    c.normal_pressure_pa = s;
    c.validate("--pressures " + std::to_string(s), r);
  }
  r.throwIfAny();
  // The fits need two widths (k_c and k_phi) and two pressures (c and phi): say so before running.
  auto distinct = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return std::unique(v.begin(), v.end()) - v.begin();
  };
  if (distinct(a.plates) < 2) throw Error("--plates: the Bekker fit needs plates of two widths or more");
  if (distinct(a.pressures) < 2)
    throw Error("--pressures: the Mohr-Coulomb fit needs shear tests at two normal pressures or more");
}

// A test whose footprint (half sizes hx, hy about the site) reaches past the bin's walls is refused.
void requireInsideBin(const std::string& what, double hx, double hy, const BevameterSite& s,
                      const DemTerrainConfig& t) {
  if (s.x_m - hx < t.bin_lo.x() || s.x_m + hx > t.bin_hi.x() || s.y_m - hy < t.bin_lo.y() ||
      s.y_m + hy > t.bin_hi.y()) {
    char m[300];
    std::snprintf(
        m, sizeof m,
        "%s at (%.3f, %.3f) spans x [%.3f, %.3f], y [%.3f, %.3f] m: beyond the bin's x [%.3f, %.3f], y "
        "[%.3f, %.3f] m (move it with --at or make it smaller)",
        what.c_str(), s.x_m, s.y_m, s.x_m - hx, s.x_m + hx, s.y_m - hy, s.y_m + hy, t.bin_lo.x(),
        t.bin_hi.x(), t.bin_lo.y(), t.bin_hi.y());
    throw Error(m);
  }
}

// The curves a previous run wrote in `dir` (--refit): plates by width and shear tests by pressure, in
// the files' order.
void readCurves(const std::string& dir, std::vector<PlateTestResult>& plates,
                std::vector<ShearTestResult>& shears) {
  auto rows = [&](const std::string& name, std::size_t columns) {
    const std::string path = dir + "/" + name;
    std::ifstream f(path);
    if (!f) throw Error("--refit: cannot read " + path);
    std::vector<std::vector<double>> out;
    std::string line;
    std::getline(f, line);  // the header
    for (int n = 2; std::getline(f, line); ++n) {
      if (line.empty()) continue;
      const std::string where = path + " line " + std::to_string(n);
      const auto v = tools::parseNumberList(where, line, "a number", tools::anyNumber);
      if (v.size() != columns)
        throw Error(where + ": " + std::to_string(v.size()) + " values, not " + std::to_string(columns));
      out.push_back(v);
    }
    return out;
  };
  for (const auto& r : rows("plate_sinkage.csv", 3)) {
    if (plates.empty() || plates.back().width_m != r[0]) plates.emplace_back().width_m = r[0];
    plates.back().curve.push_back({r[1], r[2]});
  }
  for (const auto& r : rows("shear.csv", 4)) {
    if (shears.empty() || shears.back().normal_pressure_pa != r[0])
      shears.emplace_back().normal_pressure_pa = r[0];
    shears.back().curve.push_back({r[1], r[2], r[3]});
  }
}

void say(const std::string& line) { std::fprintf(stderr, "bevameter: %s\n", line.c_str()); }
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The virtual bevameter: plate-sinkage and shear tests in a DEM bed, and their fits.",
               "bevameter"};
  Args args;
  std::string ring;
  std::vector<double> radii;
  addOptions(app, args, ring, radii);
  FEDEM_PARSE_ARGS(app, argc, argv);
  try {
    if (args.out.empty()) args.out = io::dataDirectory() + "/bevameter";
    finish(app, args, ring, radii);
    const Args& a = args;
    SceneConfig scene = io::loadSceneFile(a.config);
    if (scene.terrain.model != "dem")
      throw ConfigError(
          {a.config + ": terrain.model is '" + scene.terrain.model + "'; the bevameter needs 'dem'"});
    DemTerrainConfig& t = scene.terrain.dem;
    t.bed_file = a.bed.empty() ? io::dataPath(t.bed_file, &io::packagePathFromEnvironment) : a.bed;
    BevameterSite site;
    site.x_m = a.at.empty() ? 0.5 * (t.bin_lo.x() + t.bin_hi.x()) : a.at[0];
    site.y_m = a.at.empty() ? 0.5 * (t.bin_lo.y() + t.bin_hi.y()) : a.at[1];
    site.region_half_m = a.region_half;
    site.contact = t.wheelContact();  // the wheel's contact with the sand (seed Table 2)
    if (a.refit.empty()) {            // with --refit nothing runs
      for (double b : a.plates) {
        char what[80];
        std::snprintf(what, sizeof what, "the %.3f m plate", b);
        requireInsideBin(what, 0.5 * a.plate.length_m, 0.5 * b, site, t);
      }
      const double ring_half =
          a.shear.ring == ShearRing::kAnnular ? a.shear.outer_radius_m : 0.5 * a.shear.side_m;
      requireInsideBin(std::string("the ") + shearRingName(a.shear.ring) + " shear ring", ring_half,
                       ring_half, site, t);
    }
    const auto start = std::chrono::steady_clock::now();
    auto wall = [&]() {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };

    std::size_t spheres = 0;
    std::vector<PlateTestResult> plates;
    std::vector<ShearTestResult> shears;
    if (!a.refit.empty()) {
      readCurves(a.refit, plates, shears);  // fitted again, nothing run
    } else {
      for (double b : a.plates) {
        PlateTestConfig c = a.plate;
        c.width_m = b;
        auto dem = bedInSoilBin(t);
        spheres = dem->particles().size();
        plates.push_back(runPlateTest(*dem, site, c, &say));
      }
      for (double s : a.pressures) {
        ShearTestConfig c = a.shear;
        c.normal_pressure_pa = s;
        auto dem = bedInSoilBin(t);
        shears.push_back(runShearTest(*dem, site, c, &say));
      }
    }
    const double seconds = wall();

    const std::string mk = "mkdir -p '" + a.out + "'";
    if (std::system(mk.c_str()) != 0) throw Error("cannot create " + a.out);
    if (a.refit.empty()) {
      std::ofstream f(a.out + "/plate_sinkage.csv");
      f.precision(10);  // enough for --refit to fit the same numbers
      f << "width_m,sinkage_m,pressure_pa\n";
      for (const auto& p : plates)
        for (const auto& q : p.curve) f << p.width_m << "," << q.sinkage_m << "," << q.pressure_pa << "\n";
      std::ofstream g(a.out + "/shear.csv");
      g.precision(10);
      g << "normal_pressure_pa,displacement_m,shear_stress_pa,normal_stress_pa\n";
      for (const auto& s : shears)
        for (const auto& q : s.curve)
          g << s.normal_pressure_pa << "," << q.displacement_m << "," << q.shear_stress_pa << ","
            << q.normal_stress_pa << "\n";
      if (!f || !g) throw Error("cannot write the curves in " + a.out);
    }
    std::printf("virtual bevameter on %s (%zu spheres; %zu plates, %zu shear tests; %.0f s wall)\n",
                a.config.c_str(), spheres, plates.size(), shears.size(), seconds);
    // Each fit on its own: one that has no answer is said, and the other is still reported.
    std::string unfitted;
    BekkerFit bekker;
    try {
      bekker = fitBekker(plates, a.min_sinkage);
      std::printf(
          "  Bekker: n = %.3f, k_c = %.4g N/m^(n+1), k_phi = %.4g N/m^(n+2) (rms error of ln p %.3f over %d "
          "points)\n",
          bekker.n, bekker.k_c, bekker.k_phi, bekker.rms_log_error, bekker.points);
      for (std::size_t i = 0; i < plates.size(); ++i)
        std::printf("    plate b = %.3f m: k_c / b + k_phi = %.4g\n", plates[i].width_m, bekker.k_eq[i]);
      if (bekker.k_c_unconstrained < 0.0)
        std::printf(
            "    (k_c held at 0: unconstrained it came out %.4g, the wider plate reading as stiff or "
            "stiffer)\n",
            bekker.k_c_unconstrained);
    } catch (const Error& e) {
      unfitted = e.what();
      std::printf("  Bekker: no fit: %s\n", e.what());
    }
    const ShearFit shear = fitJanosiHanamoto(shears);
    std::printf("  Janosi-Hanamoto: c = %.0f Pa, phi = %.1f deg, K = %.4f m (rms error of tau %.0f Pa)\n",
                shear.cohesion_pa, shear.friction_angle_deg, shear.shear_modulus_m, shear.rms_error_pa);
    if (shear.shear_modulus_m < 1.1e-5 || shear.shear_modulus_m > 0.45)
      std::printf(
          "    (K is at the edge of the range searched, 1e-5 .. 0.5 m: the curves do not resolve it)\n");
    for (std::size_t i = 0; i < shears.size(); ++i)
      std::printf("    sigma %.1f kPa (held %.1f): tau_max %.1f kPa\n", 1e-3 * shears[i].normal_pressure_pa,
                  1e-3 * shear.normal_pa[i], 1e-3 * shear.peak_pa[i]);
    if (!unfitted.empty()) {
      std::fprintf(stderr, "bevameter: no Wong-Reece soil written: the plates give no Bekker fit (%s)\n",
                   unfitted.c_str());
      return 1;
    }
    WongReeceSoil soil;  // c1, c2 and the rear ratio keep their defaults: a bevameter does not measure them
    soil.n = bekker.n;
    soil.k_c = bekker.k_c;
    soil.k_phi = bekker.k_phi;
    soil.cohesion_pa = shear.cohesion_pa;
    soil.friction_angle_deg = shear.friction_angle_deg;
    soil.shear_modulus_m = shear.shear_modulus_m;
    ValidationReport check;
    soil.validate("fit", check);
    {
      std::ofstream y(a.out + "/wong_reece_fit.yaml");
      y << "# Fitted by tools/bevameter on " << a.config << " (bed " << t.bed_file << ").\n"
        << "# c1, c2 and rear_ratio are the model's defaults (a bevameter does not measure them).\n";
      if (bekker.k_c_unconstrained < 0.0)
        y << "# k_c held at 0 (unconstrained: " << bekker.k_c_unconstrained
          << "; the wider plate read as stiff or stiffer); k_phi is the plates' mean modulus.\n";
      for (const auto& p : check.problems()) y << "# NOT USABLE AS IS: " << p << "\n";
      y << "terrain:\n  wong_reece:\n    soil: custom\n    custom:\n"
        << "      n: " << soil.n << "\n      k_c: " << soil.k_c << "\n      k_phi: " << soil.k_phi
        << "\n      cohesion_pa: " << soil.cohesion_pa
        << "\n      friction_angle_deg: " << soil.friction_angle_deg
        << "\n      shear_modulus_m: " << soil.shear_modulus_m << "\n";
    }
    if (!check.problems().empty()) {
      for (const auto& p : check.problems())
        std::fprintf(stderr, "bevameter: the fit is not a valid soil: %s\n", p.c_str());
      return 1;
    }
    std::printf(a.refit.empty() ? "  wrote %s/{plate_sinkage.csv, shear.csv, wong_reece_fit.yaml}\n"
                                : "  wrote %s/wong_reece_fit.yaml\n",
                a.out.c_str());
    return 0;
  } catch (const SimulationError& e) {
    std::fprintf(stderr, "bevameter: a test diverged: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bevameter: %s\n", e.what());
    return 1;
  }
}
