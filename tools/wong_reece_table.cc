// The Wong-Reece model's steady answer for a wheel, a load and a soil, slip by slip: where W(z) = load,
// the sinkage, drawbar pull and torque; or why there is no answer (the soil does not carry the load
// within max_fraction of the radius).
//
//   wong_reece_table [--soil dry_sand|lete_sand|lunar_simulant] [--radius R] [--width B] [--load W]
//                    [--slips 0,0.1,...] [--max-fraction F] [--csv FILE]
// Exit codes: 0 every slip has an answer, 1 bad input, 3 some slip has none.
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "fedem_terramechanics/core/wong_reece.h"

using namespace fedem_terramechanics::core;

int main(int argc, char** argv) {
  std::string soil_name = "dry_sand", csv;
  double r = 0.16, b = 0.15, load = 1295.0, max_fraction = 0.5;
  std::vector<double> slips = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string k = argv[i];
      if (i + 1 >= argc) throw Error(k + " needs a value");
      const std::string v = argv[++i];
      if (k == "--soil")
        soil_name = v;
      else if (k == "--radius")
        r = std::stod(v);
      else if (k == "--width")
        b = std::stod(v);
      else if (k == "--load")
        load = std::stod(v);
      else if (k == "--max-fraction")
        max_fraction = std::stod(v);
      else if (k == "--csv")
        csv = v;
      else if (k == "--slips") {
        slips.clear();
        std::stringstream ss(v);
        std::string item;
        while (std::getline(ss, item, ',')) slips.push_back(std::stod(item));
      } else
        throw Error("unknown option " + k);
    }
    if (!(r > 0 && b > 0 && load > 0 && max_fraction > 0 && max_fraction <= 1))
      throw Error("radius, width and load must be positive and max-fraction in (0, 1]");
    const WongReeceSoil soil = wongReeceSoilPreset(soil_name);
    std::FILE* out = csv.empty() ? nullptr : std::fopen(csv.c_str(), "w");
    if (!csv.empty() && !out) throw Error("cannot write " + csv);
    if (out)
      std::fprintf(out, "slip,sinkage_m,drawbar_pull_n,torque_nm,gross_traction_n,resistance_n,answer\n");
    std::printf("Wong-Reece, %s, wheel r %.3f m b %.3f m, load %.1f N (Bekker static sinkage %.1f mm)\n",
                soil_name.c_str(), r, b, load, 1e3 * bekkerStaticSinkage(soil, r, b, load));
    std::printf("  slip  sinkage mm  drawbar pull N  torque N m\n");
    int missing = 0;
    for (double s : slips) {
      try {
        const double z = wongReeceSinkage(soil, r, b, load, s, true, max_fraction);
        const WongReeceForces f = wongReeceForces(soil, r, b, z, s);
        std::printf("  %4.2f %11.2f %15.1f %11.2f\n", s, 1e3 * z, f.drawbar_pull_n, f.torque_nm);
        if (out)
          std::fprintf(out, "%g,%.9g,%.9g,%.9g,%.9g,%.9g,yes\n", s, z, f.drawbar_pull_n, f.torque_nm,
                       f.gross_traction_n, f.resistance_n);
      } catch (const Error& e) {
        ++missing;
        std::printf("  %4.2f  no answer: %s\n", s, e.what());
        if (out) std::fprintf(out, "%g,nan,nan,nan,nan,nan,no\n", s);
      }
    }
    if (out) std::fclose(out);
    return missing ? 3 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wong_reece_table: %s\n", e.what());
    return 1;
  }
}
