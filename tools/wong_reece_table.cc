// The Wong-Reece model's steady answer for a wheel, loads and soils, slip by slip: where W(z) = load,
// the sinkage, drawbar pull and torque; or why there is no answer (the soil does not carry the load
// within max_fraction of the radius). With several loads and soils it is the model's regime map
// (scripts/plot_wong_reece_regimes.py charts it).
//
//   wong_reece_table [--soil S[,S...]] [--radius R] [--width B] [--load W[,W...]]
//                    [--slips 0,0.1,...] [--max-fraction F] [--csv FILE]
// S: dry_sand, lete_sand, lunar_simulant. The CSV has one row per soil, load and slip:
// "soil,load_n,slip,sinkage_m,sinkage_fraction,drawbar_pull_n,torque_nm,gross_traction_n,resistance_n,
// answer" (answer: yes, or no with the numbers NaN). Exit codes: 0 every cell has an answer, 1 bad
// input, 2 some cell has none (the model found no equilibrium: the run failed).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fedem_terramechanics/core/terrain/wong_reece.h"
#include "tool_args.h"

using namespace fedem_terramechanics::core;

int main(int argc, char** argv) {
  std::vector<std::string> soils{"dry_sand"};
  std::string csv;
  double r = 0.16, b = 0.15, max_fraction = 0.5;
  std::vector<double> loads{1295.0}, slips{0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  CLI::App app{"The Wong-Reece model's drawbar pull, torque and sinkage against slip.", "wong_reece_table"};
  app.add_option("--soil", soils, "soil presets, comma-separated")->delimiter(',');
  using fedem_terramechanics::tools::number;
  using fedem_terramechanics::tools::positive;
  app.add_option("--radius", r, "wheel radius [m]")->check(positive());
  app.add_option("--width", b, "wheel width [m]")->check(positive());
  app.add_option("--load", loads, "vertical loads, comma-separated [N]")->delimiter(',')->check(positive());
  app.add_option("--max-fraction", max_fraction, "largest sinkage as a fraction of the radius")
      ->check(positive());
  app.add_option("--csv", csv, "write the table as CSV");
  app.add_option("--slips", slips, "slips, comma-separated")->delimiter(',')->check(number());
  FEDEM_PARSE_ARGS(app, argc, argv);
  try {
    if (!(r > 0 && b > 0 && max_fraction > 0 && max_fraction <= 1))
      throw Error("radius and width must be positive and max-fraction in (0, 1]");
    for (double w : loads)
      if (!(w > 0)) throw Error("--load: every load must be positive");
    std::vector<WongReeceSoil> presets;
    for (const auto& name : soils) presets.push_back(wongReeceSoilPreset(name));
    std::FILE* out = csv.empty() ? nullptr : std::fopen(csv.c_str(), "w");
    if (!csv.empty() && !out) throw Error("cannot write " + csv);
    if (out)
      std::fprintf(out,
                   "soil,load_n,slip,sinkage_m,sinkage_fraction,drawbar_pull_n,torque_nm,gross_traction_n,"
                   "resistance_n,answer\n");
    int missing = 0;
    for (std::size_t si = 0; si < presets.size(); ++si)
      for (double load : loads) {
        const WongReeceSoil& soil = presets[si];
        std::printf("Wong-Reece, %s, wheel r %.3f m b %.3f m, load %.1f N (Bekker static sinkage %.1f mm)\n",
                    soils[si].c_str(), r, b, load, 1e3 * bekkerStaticSinkage(soil, r, b, load));
        std::printf("  slip  sinkage mm  drawbar pull N  torque N m\n");
        for (double s : slips) {
          try {
            const double z = wongReeceSinkage(soil, r, b, load, s, true, max_fraction);
            const WongReeceForces f = wongReeceForces(soil, r, b, z, s);
            std::printf("  %4.2f %11.2f %15.1f %11.2f\n", s, 1e3 * z, f.drawbar_pull_n, f.torque_nm);
            if (out)
              std::fprintf(out, "%s,%g,%g,%.9g,%.6g,%.9g,%.9g,%.9g,%.9g,yes\n", soils[si].c_str(), load, s, z,
                           z / r, f.drawbar_pull_n, f.torque_nm, f.gross_traction_n, f.resistance_n);
          } catch (const Error& e) {
            ++missing;
            std::printf("  %4.2f  no answer: %s\n", s, e.what());
            if (out) std::fprintf(out, "%s,%g,%g,nan,nan,nan,nan,nan,nan,no\n", soils[si].c_str(), load, s);
          }
        }
      }
    if (out) std::fclose(out);
    // A slip the model has no equilibrium for is a run that failed: exit 2, as a diverged run.
    return missing ? fedem_terramechanics::tools::kExitDiverged : fedem_terramechanics::tools::kExitDone;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wong_reece_table: %s\n", e.what());
    return 1;
  }
}
