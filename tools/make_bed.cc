// Generates a sand bed and consolidates it under gravity, writing a reusable bed file.
//
//   make_bed --config SCENE.yaml [--out BED.fedembed] [--force] [--energy-csv F] [--vtk DIR] [--xyzr F]
//            (the scene's terrain.dem: its bin, sand, generation and consolidation; writes its bed_file,
//             package:// resolved through ROS_PACKAGE_PATH; an existing bed made with the same values is
//             reused unless --force)
//   make_bed --out BED.fedembed [--box LX LY LZ] [--method hierarchical|han_feng_owen|random]
//            [--count N] [--seed S] [--youngs PA] [--friction MU] [--rolling-friction MU_R]
//            [--restitution E] [--dt S] [--max-time S] [--packing-friction MU] [--energy-csv F] [--vtk DIR]
//            [--xyzr F]
//            [--cache DIR]   (reuse DIR/bed_<hash>.fedembed when it exists; write it otherwise)
// Prints a progress line while consolidating. Exit codes: 0 done, 1 bad input, 2 diverged.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "fedem_terramechanics/core/bed_file.h"
#include "fedem_terramechanics/core/bed_generation.h"
#include "fedem_terramechanics/core/consolidation.h"
#include "fedem_terramechanics/io/particle_text.h"
#include "fedem_terramechanics/io/scene_yaml.h"
#include "fedem_terramechanics/io/urdf_wheel.h"
#include "fedem_terramechanics/io/vtk_series.h"

using namespace fedem_terramechanics;

int main(int argc, char** argv) {
  core::BedGenerationConfig gen;
  core::DemConfig dem;
  dem.particle_material = core::Material{1e8, 0.3, 2400};
  dem.particle_contact.friction = 0.5;
  dem.particle_contact.restitution = 0.3;
  dem.time_step_s = 1.5e-5;
  core::ConsolidationConfig cons;
  std::string method = "hierarchical", out, csv, vtk, xyzr, cache, config;
  bool force = false;
  core::Material bin_material{7.5e10, 0.3, 2400.0};
  core::ContactPairParams bin_contact;
  bin_contact.friction = 0.3;
  bin_contact.restitution = 0.3;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    auto val = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "make_bed: %s needs a value\n", k.c_str());
        std::exit(1);
      }
      return argv[++i];
    };
    try {
      if (k == "--box") {
        gen.box_hi.x() = std::stod(val());
        gen.box_hi.y() = std::stod(val());
        gen.box_hi.z() = std::stod(val());
      } else if (k == "--method")
        method = val();
      else if (k == "--count")
        gen.target_count = std::stoi(val());
      else if (k == "--seed")
        gen.seed = unsigned(std::stoul(val()));
      else if (k == "--youngs")
        dem.particle_material.youngs_modulus_pa = std::stod(val());
      else if (k == "--friction")
        dem.particle_contact.friction = std::stod(val());
      else if (k == "--rolling-friction")
        dem.particle_contact.rolling_friction = std::stod(val());
      else if (k == "--restitution")
        dem.particle_contact.restitution = std::stod(val());
      else if (k == "--dt")
        dem.time_step_s = std::stod(val());
      else if (k == "--max-time")
        cons.max_time_s = std::stod(val());
      else if (k == "--packing-friction")
        cons.packing_friction = std::stod(val());
      else if (k == "--out")
        out = val();
      else if (k == "--energy-csv")
        csv = val();
      else if (k == "--vtk")
        vtk = val();
      else if (k == "--xyzr")
        xyzr = val();
      else if (k == "--cache")
        cache = val();
      else if (k == "--config")
        config = val();
      else if (k == "--force")
        force = true;
      else {
        std::fprintf(stderr, "make_bed: unknown option %s\n", k.c_str());
        return 1;
      }
    } catch (const std::exception&) {
      std::fprintf(stderr, "make_bed: %s: not a number\n", k.c_str());
      return 1;
    }
  }
  if (!config.empty()) {
    try {
      const core::SceneConfig scene = io::loadSceneFile(config);
      if (scene.terrain.model != "dem") {
        std::fprintf(stderr, "make_bed: %s: terrain.model is '%s'; a bed belongs to a 'dem' terrain\n",
                     config.c_str(), scene.terrain.model.c_str());
        return 1;
      }
      const core::DemTerrainConfig& t = scene.terrain.dem;
      gen = t.generationInBin();
      dem = t.dem;
      cons = t.consolidation;
      method = t.generation_method;
      bin_material = t.bin_material;
      bin_contact = t.bin_contact;
      if (out.empty()) out = io::resolveMeshPath(t.bed_file, &io::packagePathFromEnvironment);
    } catch (const core::Error& e) {
      std::fprintf(stderr, "make_bed: %s\n", e.what());
      return 1;
    }
  } else {
    dem.domain_lo = gen.box_lo - Eigen::Vector3d::Constant(0.05);
    dem.domain_hi = gen.box_hi + Eigen::Vector3d::Constant(0.05);
  }
  if (out.empty() && cache.empty()) {
    std::fprintf(stderr, "make_bed: --config, --out or --cache is required\n");
    return 1;
  }
  core::BedDescription extra = {{"generation.method", method},
                                {"generation.count", std::to_string(gen.target_count)},
                                {"generation.seed", std::to_string(gen.seed)},
                                {"generation.radius_min_m", std::to_string(gen.radius_min_m)},
                                {"generation.radius_max_m", std::to_string(gen.radius_max_m)},
                                {"consolidation.max_time_s", std::to_string(cons.max_time_s)}};
  if (cons.packing_friction >= 0.0)  // (only then, so that the beds made before it keep their hash)
    extra.push_back({"consolidation.packing_friction", std::to_string(cons.packing_friction)});
  const core::BedDescription description = core::describeBed(dem, gen.box_lo, gen.box_hi, extra);
  if (!out.empty() && !force && cache.empty()) {
    std::ifstream probe(out);
    if (probe.good()) {
      try {
        if (core::readBedDescription(out) == description) {
          std::printf("make_bed: %s is up to date (hash %s); --force makes it again\n", out.c_str(),
                      core::bedHash(description).c_str());
          return 0;
        }
      } catch (const core::Error&) {
      }
    }
  }
  if (!cache.empty()) {
    mkdir(cache.c_str(), 0755);
    const std::string cached = cache + "/bed_" + core::bedHash(description) + ".fedembed";
    std::ifstream probe(cached);
    if (probe.good()) {
      try {
        core::loadBed(cached, description);
        std::printf("make_bed: reusing %s\n", cached.c_str());
        return 0;
      } catch (const core::Error& e) {
        std::fprintf(stderr, "make_bed: cached bed unusable (%s); making it again\n", e.what());
      }
    }
    if (out.empty()) out = cached;
  }
  try {
    const core::GeneratedBed bed = core::generateBed(method, gen);
    std::printf("make_bed: %s generated %zu spheres in %.2f s, packing fraction %.3f\n", method.c_str(),
                bed.spheres.size(), bed.seconds, bed.packing_fraction);
    core::DemSystem sys(dem);
    sys.addSurface(
        std::make_shared<core::MeshSurface>("bin", core::makeOpenBoxMesh(gen.box_lo, gen.box_hi, 8), 0),
        bin_material, bin_contact);
    for (const auto& s : bed.spheres)
      sys.particles().add(s.position_m, s.radius_m, dem.particle_material.density_kg_m3);
    std::unique_ptr<io::VtkSeries> series;
    if (!vtk.empty()) {
      series = std::make_unique<io::VtkSeries>(vtk, 1);
      series->write(sys);
    }
    // Progress: one refreshed line on a terminal, a line per 0.05 s of simulated time otherwise.
    const bool tty = isatty(fileno(stderr));
    double next_line = 0.0;
    auto progress = [&](const core::EnergySample& s) {
      if (!tty && s.time_s + 1e-9 < next_line) return;
      next_line = s.time_s + 0.05;
      std::fprintf(stderr, "%smake_bed: consolidating t = %.3f s  kinetic %.3e J  potential %.6e J%s",
                   tty ? "\r" : "", s.time_s, s.kinetic_j, s.potential_j, tty ? "   " : "\n");
    };
    const core::ConsolidationResult r = core::consolidate(sys, cons, progress);
    if (tty) std::fprintf(stderr, "\n");
    std::printf("make_bed: %s\n", r.reason.c_str());
    if (series) series->write(sys);  // frame 1: vertical displacement over the consolidation (Fig. 8)
    if (!csv.empty()) {
      std::ofstream f(csv);
      f << "time_s,kinetic_j,potential_j\n";
      for (const auto& s : r.history) f << s.time_s << ',' << s.kinetic_j << ',' << s.potential_j << '\n';
    }
    if (!xyzr.empty()) {
      std::vector<io::SphereRecord> rec;
      for (std::size_t i = 0; i < sys.particles().size(); ++i)
        rec.push_back({sys.particles().position[i], sys.particles().radius[i]});
      io::writeParticleText(xyzr, rec);
    }
    for (std::size_t k = out.find('/', 1); k != std::string::npos; k = out.find('/', k + 1))
      mkdir(out.substr(0, k).c_str(), 0755);  // the bed's folders, like mkdir -p
    core::saveBed(out, sys, description);
    std::printf("make_bed: wrote %s (hash %s)%s\n", out.c_str(), core::bedHash(description).c_str(),
                r.steady ? "" : " - NOT steady, see above");
    return 0;
  } catch (const core::SimulationError& e) {
    std::fprintf(stderr, "make_bed: %s\n", e.what());
    return 2;
  } catch (const core::Error& e) {
    std::fprintf(stderr, "make_bed: %s\n", e.what());
    return 1;
  }
}
