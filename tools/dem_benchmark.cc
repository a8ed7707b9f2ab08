// DEM throughput benchmark: a settled bed under gravity in a mesh bin, stepped with the given model.
// Reports particle-steps per second for each thread count, bytes per particle, and the share of time
// in contact detection. Measures; asserts nothing.
//
//   dem_benchmark --particles N [--bed FILE.xyzr] [--write-bed FILE.xyzr] [--steps S]
//                 [--threads 1,2] [--youngs E] [--dt DT] [--friction MU] [--restitution E]
//                 [--rolling-friction MU_R] [--rolling-model constant_torque|elastic_plastic]
//                 [--liggghts-data FILE]   (also write the bed as a LIGGGHTS data file)
//                 [--bin-stl FILE]         (and the bin's triangles as a binary STL, for LIGGGHTS)
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fedem_terramechanics/core/dem/dem_system.h"
#include "fedem_terramechanics/core/engine_build.h"
#include "fedem_terramechanics/io/particle_text.h"
#include "fedem_terramechanics/io/stl_reader.h"
#include "tool_args.h"

using namespace fedem_terramechanics;

namespace {
struct Args {
  int particles = 10000;
  std::string bed, write_bed, write_final, liggghts_data, bin_stl;
  int steps = 300;
  std::vector<int> threads{1, 2};
  double youngs = 1e8, dt = 1.5e-5, friction = 0.5, restitution = 0.5, rolling_friction = 0.0;
  std::string rolling_model = "constant_torque";
};

void addOptions(CLI::App& app, Args& a) {
  const CLI::Validator pos = fedem_terramechanics::tools::positive();
  app.add_option("--particles", a.particles, "spheres in the bed (without --bed)")->check(pos);
  app.add_option("--bed", a.bed, "x y z r text file of the bed");
  app.add_option("--write-bed", a.write_bed, "write the settled bed as x y z r text");
  app.add_option("--write-final", a.write_final,
                 "write the bed after the timed steps (the last thread count's run) as x y z r text, in "
                 "the order of --bed");
  app.add_option("--liggghts-data", a.liggghts_data, "write the bed as a LIGGGHTS data file");
  app.add_option("--bin-stl", a.bin_stl, "write the bin as STL (LIGGGHTS's mesh)");
  app.add_option("--steps", a.steps, "steps timed")->check(pos);
  app.add_option("--youngs", a.youngs, "Young's modulus [Pa]")->check(pos);
  app.add_option("--dt", a.dt, "time step [s]")->check(pos);
  app.add_option("--friction", a.friction, "friction");
  app.add_option("--rolling-friction", a.rolling_friction, "rolling friction");
  app.add_option("--rolling-model", a.rolling_model, "constant_torque | elastic_plastic");
  app.add_option("--restitution", a.restitution, "restitution");
  app.add_option("--threads", a.threads, "thread counts, comma-separated")->delimiter(',')->check(pos);
}

// Bin footprint for n spheres of 5-7 mm about 0.1 m deep, the seed's bin aspect (1500 x 480).
void binFor(int n, double& lx, double& ly) {
  const double per_m3 = 0.6 / (4.0 / 3.0 * M_PI * std::pow(0.006, 3));
  const double area = n / per_m3 / 0.1;
  ly = std::sqrt(area * 480.0 / 1500.0);
  lx = area / ly;
}

// The benchmark's bin: an open box 2 m tall, each face in 8 x 8 cells of two triangles.
core::TriangleMesh binMesh(double lx, double ly) {
  return core::makeOpenBoxMesh({0, 0, 0}, {lx, ly, 2.0}, 8);
}

// The benchmark's model in its mesh bin (the same for settling the bed and for measuring it).
std::unique_ptr<core::DemSystem> makeSystem(const Args& a, double lx, double ly) {
  core::DemConfig c;
  c.particle_material = core::Material{a.youngs, 0.3, 2400};
  c.particle_contact.friction = a.friction;
  c.particle_contact.rolling_friction = a.rolling_friction;
  c.particle_contact.rolling_model = core::rollingModelFromName(a.rolling_model);
  c.particle_contact.restitution = a.restitution;
  c.time_step_s = a.dt;
  c.domain_lo = Eigen::Vector3d(-0.1, -0.1, -0.1);
  c.domain_hi = Eigen::Vector3d(lx + 0.1, ly + 0.1, 2.0);
  auto dem = std::make_unique<core::DemSystem>(c);
  core::ContactPairParams wall;
  wall.friction = 0.3;
  wall.restitution = a.restitution;
  dem->addSurface(std::make_shared<core::MeshSurface>("bin", binMesh(lx, ly), 0), c.particle_material, wall);
  return dem;
}

// Loose jittered lattice settled under gravity for 0.3 s with the benchmark's own model, so that the
// measured bed is at rest for that model (its contacts carry the weight).
std::vector<io::SphereRecord> makeSettledBed(int n, double lx, double ly, const Args& a) {
  auto system = makeSystem(a, lx, ly);
  core::DemSystem& dem = *system;
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> r(0.005, 0.007), j(-0.0004, 0.0004);
  const double pitch = 0.0145;
  const int nx = std::max(1, int((lx - 0.016) / pitch)), ny = std::max(1, int((ly - 0.016) / pitch));
  for (int k = 0; dem.particles().size() < std::size_t(n); ++k)
    for (int y = 0; y < ny && dem.particles().size() < std::size_t(n); ++y)
      for (int x = 0; x < nx && dem.particles().size() < std::size_t(n); ++x) {
        // One draw after another: a call's arguments are evaluated in an order each compiler chooses.
        const double radius = r(rng), jx = j(rng), jy = j(rng);
        dem.particles().add({0.008 + pitch * x + jx, 0.008 + pitch * y + jy, 0.008 + pitch * k}, radius,
                            2400);
      }
  const int steps = int(std::ceil(0.3 / a.dt));
  std::fprintf(stderr, "dem_benchmark: settling %d spheres for 0.3 s (%d steps) ...\n", n, steps);
  for (int s = 0; s < steps; ++s) {
    dem.step();
    if ((s + 1) % (steps / 10) == 0)
      std::fprintf(stderr, "  %3d %%  kinetic energy %.3g J\n", 100 * (s + 1) / steps,
                   dem.particles().kineticEnergy());
  }
  const core::Particles& p = dem.particles();
  std::vector<io::SphereRecord> out;
  for (std::size_t i = 0; i < p.size(); ++i) out.push_back({p.position[i], p.radius[i]});
  return out;
}

void writeLiggghtsData(const std::string& path, const std::vector<io::SphereRecord>& s, double lx,
                       double ly) {
  std::ofstream out(path);
  out.precision(17);
  out << "LIGGGHTS data file written by dem_benchmark\n\n" << s.size() << " atoms\n1 atom types\n\n";
  out << "0 " << lx << " xlo xhi\n0 " << ly << " ylo yhi\n0 1.0 zlo zhi\n\nAtoms\n\n";
  for (std::size_t i = 0; i < s.size(); ++i)
    out << i + 1 << " 1 " << 2 * s[i].radius_m << " 2400 " << s[i].position_m.x() << ' '
        << s[i].position_m.y() << ' ' << s[i].position_m.z() << '\n';
}
}  // namespace

// FNV-1a over the bits of every position, velocity and spin: equal digests mean bit-identical states
// (two builds, or a change meant to leave the trajectory as it was).
static std::uint64_t stateDigest(const core::Particles& p) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const std::vector<Eigen::Vector3d>& a) {
    for (const auto& v : a)
      for (int k = 0; k < 3; ++k) {
        std::uint64_t bits;
        std::memcpy(&bits, &v[k], sizeof bits);
        h = (h ^ bits) * 1099511628211ull;
      }
  };
  mix(p.position);
  mix(p.velocity);
  mix(p.angular_velocity);
  return h;
}

// The particles in identity order (the order they were added in), for comparing two runs.
static void writeFinalBed(const std::string& path, const core::Particles& p) {
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  std::vector<io::SphereRecord> out;
  for (std::size_t k : order) out.push_back({p.position[k], p.radius[k]});
  io::writeParticleText(path, out);
}

int run(const Args& a);

int main(int argc, char** argv) {
  CLI::App app{"Times the DEM engine on a settled bed in a bin (ns per particle-step).", "dem_benchmark"};
  Args args;
  addOptions(app, args);
  FEDEM_PARSE_ARGS(app, argc, argv);
  try {
    return run(args);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dem_benchmark: %s\n", e.what());
    return 1;
  }
}

int run(const Args& a) {
  std::vector<io::SphereRecord> bed;
  double lx, ly;
  if (!a.bed.empty()) {
    try {
      bed = io::readParticleText(a.bed);
    } catch (const core::Error& e) {
      std::fprintf(stderr, "dem_benchmark: %s\n", e.what());
      return 1;
    }
    lx = ly = 0;
    for (const auto& s : bed) {
      lx = std::max(lx, s.position_m.x() + s.radius_m);
      ly = std::max(ly, s.position_m.y() + s.radius_m);
    }
  } else {
    binFor(a.particles, lx, ly);
    bed = makeSettledBed(a.particles, lx, ly, a);
  }
  if (!a.write_bed.empty()) io::writeParticleText(a.write_bed, bed);
  if (!a.liggghts_data.empty()) writeLiggghtsData(a.liggghts_data, bed, lx, ly);
  if (!a.bin_stl.empty()) io::writeBinaryStl(binMesh(lx, ly), a.bin_stl);

  std::printf("engine: %s\n", core::enginePath());
  std::printf(
      "bed: %zu spheres, bin %.3f x %.3f m; model: Hertz-Mindlin, E = %g Pa, nu = 0.3, mu = %g, e = %g, "
      "rolling friction %g (%s), dt = %g s, %d steps\n",
      bed.size(), lx, ly, a.youngs, a.friction, a.restitution, a.rolling_friction, a.rolling_model.c_str(),
      a.dt, a.steps);
  std::printf("%8s %8s %16s %12s %14s %12s %10s %8s %13s %8s %9s\n", "threads", "spheres", "particle-steps/s",
              "ns/p-step", "contact det. %", "contacts/p", "bytes/p", "pairs %", "walls+kick2 %", "kick1 %",
              "listed/p");
  for (int t : a.threads) {
    omp_set_num_threads(t);
    auto system = makeSystem(a, lx, ly);
    core::DemSystem& dem = *system;
    for (const auto& s : bed) dem.particles().add(s.position_m, s.radius_m, 2400);
    try {
      for (int s = 0; s < 20; ++s) dem.step();  // warm-up: first list, first contacts
      const core::DemTimings t0 = dem.timings();
      const auto start = std::chrono::steady_clock::now();
      for (int s = 0; s < a.steps; ++s) dem.step();
      const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const core::DemTimings t1 = dem.timings();
      const double total = (t1.neighbor_s + t1.pair_s + t1.surface_s + t1.integrate_s + t1.guard_s) -
                           (t0.neighbor_s + t0.pair_s + t0.surface_s + t0.integrate_s + t0.guard_s);
      const double detect = t1.neighbor_s - t0.neighbor_s, pairs = t1.pair_s - t0.pair_s,
                   walls = t1.surface_s - t0.surface_s, integrate = t1.integrate_s - t0.integrate_s;
      const double ps = double(bed.size()) * a.steps / wall_s;
      // (listed/p: the pairs the neighbour list holds, counted as contacts/p counts the touching ones.)
      const double listed = double(dem.neighbors().begin(dem.particles().size()));
      std::printf("%8d %8zu %16.3e %12.1f %14.1f %12.2f %10.0f %8.1f %13.1f %8.1f %9.2f\n", t, bed.size(), ps,
                  1e9 / ps, 100.0 * detect / total, 2.0 * dem.pairContacts() / double(bed.size()),
                  dem.bytesPerParticle(), 100.0 * pairs / total, 100.0 * walls / total,
                  100.0 * integrate / total, 2.0 * listed / double(bed.size()));
      std::fprintf(stderr, "dem_benchmark: %d thread(s): state digest %016llx\n", t,
                   static_cast<unsigned long long>(stateDigest(dem.particles())));
      if (!a.write_final.empty()) writeFinalBed(a.write_final, dem.particles());
    } catch (const core::Error& e) {
      std::fprintf(stderr, "dem_benchmark: %s\n", e.what());
      return 1;
    }
  }
  return 0;
}
