#include "fedem_terramechanics/core/terrain/dem_terrain.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "fedem_terramechanics/core/dem/dem_state_file.h"

namespace fedem_terramechanics {
namespace core {

void DemTerrainConfig::validate(const std::string& path, ValidationReport& r) const {
  r.require(!bed_file.empty(), path + ".bed_file", "''", "a bed file made by make_bed");
  r.require(bin_lo.allFinite() && bin_hi.allFinite() && (bin_hi.array() > bin_lo.array()).all(),
            path + ".bin_hi_m", "", "above bin_lo_m on every axis");
  dem.validate(path, r);
  bin_material.validate(path + ".bin_material", r);
  bin_contact.validate(path + ".bin_contact", r);
  wheel_contact.validate(path + ".wheel_contact", r);
  const std::vector<std::string> methods = bedGenerationMethodNames();
  r.require(std::find(methods.begin(), methods.end(), generation_method) != methods.end(),
            path + ".generation_method", generation_method, "{random, han_feng_owen, hierarchical}");
  generationInBin().validate(path + ".generation", r);
  consolidation.validate(path + ".consolidation", r);
  r.require(coarse_grain >= 1.0 && coarse_grain <= 10.0, path + ".coarse_grain", coarse_grain, "[1, 10]");
  r.require(active_region.behind_m >= 0.0 && std::isfinite(active_region.behind_m),
            path + ".active_region.behind_m", active_region.behind_m, "[0, inf) m");
  r.require(active_region.ahead_m > 0.0 && std::isfinite(active_region.ahead_m),
            path + ".active_region.ahead_m", active_region.ahead_m, "(0, inf) m");
}

namespace {
ContactPairParams coarseGrained(ContactPairParams p, double f) {
  p.normal_damping_rate_per_s /= f;
  p.tangential_damping_rate_per_s /= f;
  return p;
}
}  // namespace

DemConfig DemTerrainConfig::demConfig() const {
  DemConfig d = dem;
  d.particle_contact = coarseGrained(d.particle_contact, coarse_grain);
  return d;
}
ContactPairParams DemTerrainConfig::binContact() const { return coarseGrained(bin_contact, coarse_grain); }
ContactPairParams DemTerrainConfig::wheelContact() const {
  return coarseGrained(wheel_contact, coarse_grain);
}

namespace {
// The values a bed must have been made with to serve this terrain.
BedDescription bedFor(const DemTerrainConfig& c) { return describeBed(c.demConfig(), c.bin_lo, c.bin_hi); }

// The bed's spheres must be of the scene's radius range (a bed of coarse-grained or other sand is
// refused): the range is not part of the description a bed is checked against, so the spheres are.
void checkRadii(const DemTerrainConfig& c, const Particles& p) {
  const BedGenerationConfig g = c.generationInBin();
  double lo = INFINITY, hi = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    lo = std::min(lo, p.radius[i]);
    hi = std::max(hi, p.radius[i]);
  }
  const double tol = 1e-9 * g.radius_max_m;
  if (lo < g.radius_min_m - tol || hi > g.radius_max_m + tol) {
    std::ostringstream s;
    s << "bed file '" << c.bed_file << "' holds spheres of radius " << lo * 1e3 << " to " << hi * 1e3
      << " mm; the scene's sand is " << g.radius_min_m * 1e3 << " to " << g.radius_max_m * 1e3
      << " mm (terrain.dem.generation radii x coarse_grain " << c.coarse_grain
      << "): make the bed for this scene (make_bed --config <this scene>)";
    throw ConfigError({s.str()});
  }
}

RigidTerrainConfig levelled(RigidTerrainConfig strip, const DemTerrainConfig& c, double bed_top_m) {
  if (c.level_strip_with_bed) strip.surface_z_m = bed_top_m;
  return strip;
}
}  // namespace

DemState loadBedFor(const DemTerrainConfig& c) {
  {
    std::ifstream probe(c.bed_file);
    if (!probe)
      throw ConfigError({"terrain.dem.bed_file = '" + c.bed_file +
                         "' cannot be read: make the bed first (make_bed --config <this scene>)"});
  }
  DemState s = loadBed(c.bed_file, bedFor(c));
  if (s.particles.size() == 0) throw ConfigError({"bed file '" + c.bed_file + "' holds no spheres"});
  checkRadii(c, s.particles);
  return s;
}

std::unique_ptr<DemSystem> bedInSoilBin(const DemTerrainConfig& c) {
  auto dem = std::make_unique<DemSystem>(withoutRunReductions(c.demConfig()));
  dem->addSurface(std::make_shared<MeshSurface>("soil_bin", makeOpenBoxMesh(c.bin_lo, c.bin_hi, 8), 1),
                  c.bin_material, c.binContact());
  dem->setState(loadBedFor(c));
  return dem;
}

double meanColumnTop(const Particles& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  if (p.size() == 0 || !(r_max > 0.0)) return NAN;
  const double bin = 2.0 * r_max;
  const int nx = std::max(1, int((hi.x() - lo.x()) / bin)), ny = std::max(1, int((hi.y() - lo.y()) / bin));
  std::vector<double> top(std::size_t(nx) * ny, -INFINITY);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector3d& c = p.position[i];
    if (c.x() < lo.x() || c.x() >= hi.x() || c.y() < lo.y() || c.y() >= hi.y()) continue;
    const int ix = std::min(nx - 1, int((c.x() - lo.x()) / bin)),
              iy = std::min(ny - 1, int((c.y() - lo.y()) / bin));
    double& t = top[std::size_t(ix) * ny + iy];
    t = std::max(t, c.z() + p.radius[i]);
  }
  double sum = 0.0;
  int n = 0;
  for (double t : top)
    if (std::isfinite(t)) {
      sum += t;
      ++n;
    }
  return n ? sum / n : NAN;
}

DemTerrain::DemTerrain(const DemTerrainConfig& c, const RigidTerrainConfig& strip,
                       const std::vector<TerrainBody>& bodies, const WheelContactConfig& wheel_contact)
    : config_(c),
      initial_(loadBedFor(c)),
      bed_top_m_(meanColumnTop(initial_.particles, c.bin_lo, c.bin_hi)),
      strip_(levelled(strip, c, bed_top_m_), bodies, wheel_contact),
      dem_(c.demConfig()) {
  // Levelled: the bin's front wall (x = bin_lo, where the strip leads in) ends at the sand surface too.
  const double front_top = c.level_strip_with_bed ? std::min(bed_top_m_, c.bin_hi.z()) : NAN;
  dem_.addSurface(
      std::make_shared<MeshSurface>("soil_bin", makeOpenBoxMesh(c.bin_lo, c.bin_hi, 8, front_top), 1),
      c.bin_material, c.binContact());
  // The strip is a surface of the sand too: grains the wheel throws back over the front wall land on it.
  const RigidTerrainConfig& sc = strip_.config();
  dem_.addSurface(std::make_shared<MeshSurface>(
                      "hard_strip",
                      makeRectangleMesh(sc.x_start_m, sc.x_start_m + sc.length_m, -0.5 * sc.width_m,
                                        0.5 * sc.width_m, sc.surface_z_m, sc.cells_x, sc.cells_y),
                      3),
                  sc.material, c.binContact());
  // The lab floor under the whole domain, just below the bin: grains the wheel flings out of the bin
  // land there (as in a lab) instead of falling out of the domain and stopping the run.
  {
    const Eigen::Vector3d lo = c.dem.domain_lo, hi = c.dem.domain_hi;
    const double z = c.bin_lo.z() - 0.02;
    if (z > lo.z())
      dem_.addSurface(std::make_shared<MeshSurface>(
                          "lab_floor", makeRectangleMesh(lo.x(), hi.x(), lo.y(), hi.y(), z, 8, 8), 4),
                      c.bin_material, c.binContact());
  }
  for (const TerrainBody& b : bodies) {
    wheel_radii_.push_back(b.wheel.radius_m);
    wheel_surfaces_.push_back(dem_.addSurface(
        std::make_shared<MeshSurface>(bodies.size() == 1 ? "wheel" : b.wheel.link_name, b.wheel.mesh, 2),
        wheel_contact.material, c.wheelContact()));
  }
  dem_.setState(initial_);
}

BedDescription DemTerrain::expectedBed() const { return bedFor(config_); }

void DemTerrain::step(const std::vector<WheelKinematics>& bodies, double dt,
                      std::vector<TerrainForces>& forces) {
  checkBodyCount(bodies.size(), "kinematics");
  const double dem_dt = config_.dem.time_step_s;
  const int substeps = int(std::lround(dt / dem_dt));
  if (substeps < 1 || std::abs(substeps * dem_dt - dt) > 1e-9 * dt) {
    std::ostringstream s;
    s << "the rig's step " << dt << " s is not a whole number of DEM steps of " << dem_dt << " s";
    throw ConfigError({s.str()});
  }
  strip_.step(bodies, dt, forces);
  const std::size_t n = bodies.size();
  sums_.assign(n, TerrainForces());
  for (int k = 0; k < substeps; ++k) {
    regions_.clear();
    for (std::size_t b = 0; b < n; ++b) {
      // The wheels move on during the substeps (their velocities held over the rig's step).
      WheelKinematics kin = bodies[b];
      kin.pose.pretranslate(k * dem_dt * bodies[b].linear_velocity);
      DemSurface& w = dem_.surface(wheel_surfaces_[b]);
      w.surface->setMotion(kin.pose, bodies[b].linear_velocity, bodies[b].angular_velocity);
      w.reference_point = kin.pose.translation();
      w.traction_direction = wheelHeading(kin.pose.linear()).forward;
      const double x = w.reference_point.x();
      regions_.emplace_back(Eigen::Vector3d(x - config_.active_region.behind_m, -INFINITY, -INFINITY),
                            Eigen::Vector3d(x + config_.active_region.ahead_m, INFINITY, INFINITY));
    }
    if (config_.active_region.enabled) dem_.setActiveRegions(regions_);
    dem_.step();
    for (std::size_t b = 0; b < n; ++b) {
      const DemSurface& w = dem_.surface(wheel_surfaces_[b]);
      TerrainForces& sum = sums_[b];
      sum.force_n += w.force_n;
      sum.torque_nm += w.torque_nm;
      sum.gross_traction_n += w.gross_traction_n;
      sum.resistance_n += w.resistance_n;
      sum.contacts = w.contacts;
    }
  }
  for (std::size_t b = 0; b < n; ++b) {
    const TerrainForces& sum = sums_[b];
    TerrainForces& out = forces[b];
    addMean(out, sum, substeps);
    out.contacts += sum.contacts;
    const Eigen::Vector3d c = bodies[b].pose.translation();
    out.sinkage_m = wheelSinkage(surfaceHeight(c.x(), c.y()), wheel_radii_[b], bodies[b]);
  }
}

bool DemTerrain::softGroundAt(double x, double y) const {
  return x >= config_.bin_lo.x() && x <= config_.bin_hi.x() && y >= config_.bin_lo.y() &&
         y <= config_.bin_hi.y();
}

double DemTerrain::surfaceHeight(double x, double y) const {
  return softGroundAt(x, y) ? bed_top_m_ : strip_.surfaceHeight(x, y);
}

TerrainCost DemTerrain::cost() const {
  const DemTimings& t = dem_.timings();
  TerrainCost c;
  c.particle_steps = double(dem_.movedParticleSteps());
  c.lists_s = t.neighbor_s;
  c.active_s = t.active_s;
  c.pairs_s = t.pair_s;
  c.surfaces_s = t.surface_s;
  c.integrate_s = t.integrate_s;
  c.guards_s = t.guard_s;
  return c;
}

double DemTerrain::highestPointUnder(double x, double y, double hx, double hy) const {
  double top = surfaceHeight(x, y);
  if (!std::isfinite(top)) top = -INFINITY;
  const Particles& p = dem_.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector3d& c = p.position[i];
    if (std::abs(c.x() - x) <= hx + p.radius[i] && std::abs(c.y() - y) <= hy + p.radius[i])
      top = std::max(top, c.z() + p.radius[i]);
  }
  return std::isfinite(top) ? top : surfaceHeight(x, y);
}

double DemTerrain::stableTimeStep(const std::vector<double>& loads_n) const {
  return std::min(strip_.stableTimeStep(loads_n), dem_.timeScales().max_time_step_s);
}

double DemTerrain::couplingTimeStep(const std::vector<double>& loads_n) const {
  return strip_.stableTimeStep(loads_n);
}

void DemTerrain::samplePoints(std::vector<TerrainPoint>& out) const {
  const Particles& p = dem_.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    out.push_back({p.position[i].cast<float>(), float(p.radius[i]), p.velocity[i].cast<float>(),
                   std::uint32_t(p.id[i])});
}

void DemTerrain::reset() {
  strip_.reset();
  dem_.setState(initial_);
}

void DemTerrain::saveState(ByteWriter& w) const {
  strip_.saveState(w);
  writeDemState(w, dem_.state());
  const DemSystem::RunCounters c = dem_.runCounters();
  writeVector(w, c.rest_steps);
  w.u64(c.removed);
  w.f64(c.surface_power_w);
  w.u64(c.elastic_pending ? 1 : 0);
}

void DemTerrain::restoreState(ByteReader& r) {
  strip_.restoreState(r);
  dem_.setState(readDemState(r));
  DemSystem::RunCounters c;
  c.rest_steps = readVector<std::uint32_t>(r);
  c.removed = r.u64();
  c.surface_power_w = r.f64();
  c.elastic_pending = r.u64() != 0;
  dem_.restoreRunCounters(std::move(c));
}

}  // namespace core
}  // namespace fedem_terramechanics
