// The seed's Fig. 6: time to generate a given number of spheres with Han, Feng & Owen's method and
// with the hierarchical method, in the seed's 2000 x 640 x 380 mm box and its 1500 x 480 x 280 mm bin,
// plus pouring the same count under gravity with the DEM engine. Writes a CSV; measures only.
//
//   bed_study [--out FILE.csv] [--counts 2000,5000,...] [--pour-max N] [--seed S]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fedem_terramechanics/core/bed/bed_generation.h"
#include "fedem_terramechanics/core/dem/dem_system.h"
#include "tool_args.h"

using namespace fedem_terramechanics::core;

namespace {
struct Row {
  std::string method, box;
  int target;
  std::size_t count;
  double seconds, fraction, height;
  long queries;
  double simulated_s = 0.0;  ///< pour only: simulated time until at rest (or the limit)
  bool steady = true;        ///< pour only: came to rest within the limit
};

// The container a DEM user pours the count into: the bin's footprint, walls raised until the spheres
// fit loosely (solid fraction 0.2, below the random placement's 0.25 stop), as LIGGGHTS users insert
// above the bin and let it fall.
BedGenerationConfig pourContainer(const BedGenerationConfig& c) {
  BedGenerationConfig p = c;
  const double a = c.radius_min_m, b = c.radius_max_m;
  const double mean_r3 = b > a ? (b * b * b * b - a * a * a * a) / (4.0 * (b - a)) : a * a * a;
  const double solid = c.target_count * 4.0 / 3.0 * M_PI * mean_r3;
  const Eigen::Vector3d size = c.box_hi - c.box_lo;
  p.box_hi.z() = c.box_lo.z() + std::max(size.z(), solid / (0.2 * size.x() * size.y()));
  return p;
}

// Pour: random loose placement in the raised container, then the DEM settles it under gravity
// (E = 1e8 Pa, mu = 0.5, e = 0.3) until the kinetic energy is below 1e-4 of the potential energy
// released, or 1.5 s of simulated time past the fall from the container's top.
Row pour(const BedGenerationConfig& bin, const std::string& box) {
  const auto start = std::chrono::steady_clock::now();
  const BedGenerationConfig c = pourContainer(bin);
  GeneratedBed loose = generateRandomBed(c);
  DemConfig d;
  d.particle_material = Material{1e8, 0.3, 2400};
  d.particle_contact.friction = 0.5;
  d.particle_contact.restitution = 0.3;
  d.time_step_s = 1.5e-5;
  d.domain_lo = c.box_lo - Eigen::Vector3d::Constant(0.05);
  d.domain_hi = c.box_hi + Eigen::Vector3d::Constant(0.05);
  DemSystem dem(d);
  ContactPairParams wall;
  wall.friction = 0.3;
  wall.restitution = 0.3;
  dem.addSurface(std::make_shared<MeshSurface>("bin", makeOpenBoxMesh(c.box_lo, c.box_hi, 8), 0),
                 d.particle_material, wall);
  for (const auto& s : loose.spheres) dem.particles().add(s.position_m, s.radius_m, 2400);
  const double pe0 = dem.potentialEnergy();
  const double fall_s = std::sqrt(2.0 * (c.box_hi.z() - c.box_lo.z()) / 9.81);
  const int steps = int((1.5 + fall_s) / d.time_step_s), report = int(0.05 / d.time_step_s);
  bool steady = false;
  int s = 0;
  for (; s < steps && !steady; ++s) {
    dem.step();
    if (s > 2000 && s % 200 == 0)
      steady = dem.particles().kineticEnergy() < 1e-4 * (pe0 - dem.potentialEnergy());
    if (s % report == 0 && c.target_count >= 30000) {
      std::fprintf(stderr, "  pour %d: t %.2f s of at most %.2f, KE/PE released %.1e\n", c.target_count,
                   s * d.time_step_s, steps * d.time_step_s,
                   dem.particles().kineticEnergy() / std::max(1e-30, pe0 - dem.potentialEnergy()));
    }
  }
  std::vector<Sphere> settled;
  for (std::size_t i = 0; i < dem.particles().size(); ++i)
    settled.push_back({dem.particles().position[i], dem.particles().radius[i]});
  Row r{"dem_pour", box, c.target_count, settled.size(), 0, 0, 0, 0, s * d.time_step_s, steady};
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  double top = c.box_lo.z();
  for (const auto& s : settled) top = std::max(top, s.position_m.z() + s.radius_m);
  r.height = top - c.box_lo.z() - 2 * c.radius_max_m;
  r.fraction =
      slabPackingFraction(settled, bin.box_lo, bin.box_hi, bin.box_lo.z(), bin.box_lo.z() + r.height);
  return r;
}
}  // namespace

int main(int argc, char** argv) {
  std::string out = "bed_study.csv";
  std::vector<int> counts{2000, 5000, 10000, 17000, 30000, 50000};
  int pour_max = 17000;
  unsigned seed = 1;
  CLI::App app{"The bed generators' cost and packing against the sphere count (the seed's Fig. 6).",
               "bed_study"};
  app.add_option("--out", out, "CSV to write");
  app.add_option("--counts", counts, "sphere counts, comma-separated")->delimiter(',');
  app.add_option("--pour-max", pour_max, "largest count also poured (the slow reference)");
  app.add_option("--seed", seed, "random seed");
  FEDEM_PARSE_ARGS(app, argc, argv);
  std::vector<Row> rows;
  auto run = [&](const char* box, const Eigen::Vector3d& hi, int n) {
    BedGenerationConfig c;
    c.box_hi = hi;
    c.target_count = n;
    c.seed = seed;
    for (auto* gen : {&generateHanFengOwenBed, &generateHierarchicalBed}) {
      const GeneratedBed b = gen(c);
      rows.push_back({b.method, box, n, b.spheres.size(), b.seconds, b.packing_fraction, b.bed_height_m,
                      b.neighbour_queries});
      const Row& r = rows.back();
      std::printf("%-14s %-16s %7d %7zu %9.2f s  phi %.3f  height %.3f m  queries %ld\n", r.method.c_str(),
                  box, n, r.count, r.seconds, r.fraction, r.height, r.queries);
      std::fflush(stdout);
    }
    if (n <= pour_max) {
      rows.push_back(pour(c, box));
      const Row& r = rows.back();
      std::printf("%-14s %-16s %7d %7zu %9.2f s  phi %.3f  height %.3f m  simulated %.2f s%s\n",
                  r.method.c_str(), box, n, r.count, r.seconds, r.fraction, r.height, r.simulated_s,
                  r.steady ? "" : "  NOT at rest");
      std::fflush(stdout);
    }
  };
  for (int n : counts) run("2000x640x380mm", Eigen::Vector3d(2.0, 0.64, 0.38), n);
  run("1500x480x280mm", Eigen::Vector3d(1.5, 0.48, 0.28), 93024);
  std::ofstream f(out);
  f << "method,box,target,count,seconds,packing_fraction,bed_height_m,neighbour_queries,simulated_s,steady\n";
  for (const auto& r : rows)
    f << r.method << ',' << r.box << ',' << r.target << ',' << r.count << ',' << r.seconds << ','
      << r.fraction << ',' << r.height << ',' << r.queries << ',' << r.simulated_s << ',' << r.steady << '\n';
  std::printf("wrote %s\n", out.c_str());
  return 0;
}
