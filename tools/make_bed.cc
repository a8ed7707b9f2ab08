// Generates a sand bed and consolidates it under gravity, writing a reusable bed file.
//
//   make_bed --config SCENE.yaml [--out BED.fedembed] [--force] [--energy-csv F] [--vtk DIR] [--xyzr F]
//            (the scene's terrain.dem: its bin, sand, generation and consolidation; writes its bed_file,
//             a relative one under the data directory, $ROS_HOME/fedem_terramechanics by default; an
//             existing bed made with the same values is reused unless --force)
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
#include <memory>
#include <string>

#include "fedem_terramechanics/io/bed_maker.h"
#include "fedem_terramechanics/io/particle_text.h"
#include "fedem_terramechanics/io/scene_yaml.h"
#include "fedem_terramechanics/io/vtk_series.h"
#include "tool_args.h"

using namespace fedem_terramechanics;

int main(int argc, char** argv) {
  io::BedJob job;  // the settings without --config
  core::BedGenerationConfig& gen = job.generation;
  core::DemConfig& dem = job.dem;
  dem.particle_material = core::Material{1e8, 0.3, 2400};
  dem.particle_contact.friction = 0.5;
  dem.particle_contact.restitution = 0.3;
  dem.time_step_s = 1.5e-5;
  core::ConsolidationConfig& cons = job.consolidation;
  std::string& method = job.method;
  std::string out, csv, vtk, xyzr, cache, config;
  bool force = false;
  job.bin_contact.friction = 0.3;
  job.bin_contact.restitution = 0.3;
  CLI::App app{"Generates a sand bed and consolidates it under gravity, writing a reusable bed file.",
               "make_bed"};
  app.add_option("--config", config, "scene YAML: its terrain.dem says everything; writes its bed_file");
  app.add_option("--out", out, "bed file to write (with --config: instead of the scene's bed_file)");
  app.add_flag("--force", force, "make it again even when an up-to-date bed is there");
  std::vector<double> box;
  app.add_option("--box", box, "bin size LX LY LZ [m] (without --config)")->expected(3);
  app.add_option("--method", method, "hierarchical | han_feng_owen | random");
  app.add_option("--count", gen.target_count, "number of spheres")->check(tools::number());
  app.add_option("--seed", gen.seed, "random seed")->check(tools::number());
  app.add_option("--youngs", dem.particle_material.youngs_modulus_pa, "sand Young's modulus [Pa]")
      ->check(tools::number());
  app.add_option("--friction", dem.particle_contact.friction, "sand-sand friction")->check(tools::number());
  app.add_option("--rolling-friction", dem.particle_contact.rolling_friction, "sand-sand rolling friction")
      ->check(tools::number());
  app.add_option("--restitution", dem.particle_contact.restitution, "sand-sand restitution")
      ->check(tools::number());
  app.add_option("--dt", dem.time_step_s, "time step [s]")->check(tools::number());
  app.add_option("--max-time", cons.max_time_s, "longest consolidation [s]")->check(tools::number());
  app.add_option("--packing-friction", cons.packing_friction, "friction while packing (-1: the sand's)")
      ->check(tools::number());
  app.add_option("--energy-csv", csv, "write the consolidation's energy history");
  app.add_option("--vtk", vtk, "write VTK frames before and after consolidation into this folder");
  app.add_option("--xyzr", xyzr, "write the consolidated spheres as x y z r text");
  app.add_option("--cache", cache, "reuse DIR/bed_<hash>.fedembed when it exists; write it otherwise");
  FEDEM_PARSE_ARGS(app, argc, argv);
  if (box.size() == 3) gen.box_hi = Eigen::Vector3d(box[0], box[1], box[2]);
  if (!config.empty()) {
    try {
      const std::string saved_out = out;
      job = io::bedJobFromScene(io::loadSceneFile(config), config);
      if (!saved_out.empty()) job.out = saved_out;
      out = job.out;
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
  const core::BedDescription description = job.description();
  if (!out.empty() && !force && cache.empty() && io::bedUpToDate(out, description)) {
    std::printf("make_bed: %s is up to date (hash %s); --force makes it again\n", out.c_str(),
                core::bedHash(description).c_str());
    return 0;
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
  job.out = out;
  try {
    std::unique_ptr<io::VtkSeries> series;
    if (!vtk.empty()) series = std::make_unique<io::VtkSeries>(vtk, 1);
    // Progress: one refreshed line on a terminal, a line per 0.05 s of simulated time otherwise.
    const bool tty = isatty(fileno(stderr));
    double next_line = 0.0;
    auto progress = [&](const core::EnergySample& s) {
      if (!tty && s.time_s + 1e-9 < next_line) return;
      next_line = s.time_s + 0.05;
      std::fprintf(stderr, "%smake_bed: consolidating t = %.3f s  kinetic %.3e J  potential %.6e J%s",
                   tty ? "\r" : "", s.time_s, s.kinetic_j, s.potential_j, tty ? "   " : "\n");
    };
    auto before = [&](const core::DemSystem& sys) {
      std::printf("make_bed: %s generated %zu spheres, consolidating ...\n", method.c_str(),
                  sys.particles().size());
      std::fflush(stdout);
      if (series) series->write(sys);  // frame 0
    };
    auto after = [&](const core::DemSystem& sys) {
      if (tty) std::fprintf(stderr, "\n");
      if (series) series->write(sys);  // frame 1: vertical displacement over the consolidation (Fig. 8)
      if (!xyzr.empty()) {
        std::vector<io::SphereRecord> rec;
        for (std::size_t i = 0; i < sys.particles().size(); ++i)
          rec.push_back({sys.particles().position[i], sys.particles().radius[i]});
        io::writeParticleText(xyzr, rec);
      }
    };
    const io::MadeBed made = io::makeBed(job, progress, before, after);
    const core::ConsolidationResult& r = made.consolidation;
    std::printf("make_bed: generated in %.2f s, packing fraction %.3f; %s\n", made.generation_s,
                made.generated_packing_fraction, r.reason.c_str());
    if (!csv.empty()) {
      std::ofstream f(csv);
      f << "time_s,kinetic_j,potential_j\n";
      for (const auto& s : r.history) f << s.time_s << ',' << s.kinetic_j << ',' << s.potential_j << '\n';
    }
    std::printf("make_bed: wrote %s (hash %s)%s\n", made.path.c_str(), made.hash.c_str(),
                r.steady ? "" : " - NOT steady, see above");
    return tools::kExitDone;
  } catch (const core::SimulationError& e) {
    std::fprintf(stderr, "make_bed: %s\n", e.what());
    return tools::kExitDiverged;
  } catch (const core::Error& e) {
    std::fprintf(stderr, "make_bed: %s\n", e.what());
    return tools::kExitBadInput;
  }
}
