#include "fedem_terramechanics/core/terrain/wong_reece_terrain.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace fedem_terramechanics {
namespace core {

namespace {
constexpr double kMaxRutCells = 4e6;  // 32 MB of rut
}  // namespace

void WongReeceConfig::validate(const std::string& path, ValidationReport& r) const {
  if (soil == "custom") {
    custom.validate(path + ".custom", r);
  } else {
    const auto names = wongReeceSoilPresetNames();
    std::string list;
    for (const auto& n : names) list += n + ", ";
    r.require(std::find(names.begin(), names.end(), soil) != names.end(), path + ".soil", soil,
              "{" + list + "custom}");
  }
  r.require(std::isfinite(x_start_m), path + ".x_start_m", x_start_m, "a finite position");
  r.require(length_m > 0.0 && std::isfinite(length_m), path + ".length_m", length_m, "(0, inf) m");
  r.require(width_m > 0.0 && std::isfinite(width_m), path + ".width_m", width_m, "(0, inf) m");
  r.require(std::isfinite(surface_z_m), path + ".surface_z_m", surface_z_m, "a finite height");
  r.require(quadrature_points >= 8 && quadrature_points <= 100000, path + ".quadrature_points",
            quadrature_points, "[8, 100000]");
  r.require(max_sinkage_fraction > 0.0 && max_sinkage_fraction <= 1.0, path + ".max_sinkage_fraction",
            max_sinkage_fraction, "(0, 1]");
  r.require(damping_ratio >= 0.0 && damping_ratio <= 10.0, path + ".damping_ratio", damping_ratio, "[0, 10]");
  // (The rut is a field of square cells over the soil: a cell far finer than a wheel is refused before
  // it takes the memory.)
  const double cells = std::ceil(length_m / rut_cell_m) * std::ceil(width_m / rut_cell_m);
  r.require(rut_cell_m > 0.0 && rut_cell_m <= length_m && cells <= kMaxRutCells, path + ".rut_cell_m",
            rut_cell_m, "(0, length_m], at most 4e6 cells over length_m x width_m");
}

namespace {
std::unique_ptr<RigidTerrain> stripBefore(const RigidTerrainConfig& strip, double soil_start,
                                          const std::vector<TerrainBody>& bodies,
                                          const WheelContactConfig& contact) {
  RigidTerrainConfig c = strip;
  c.length_m = std::min(c.length_m, soil_start - c.x_start_m);
  if (!(c.length_m > 0.0)) return nullptr;
  c.cells_x = std::max(1, int(std::lround(strip.cells_x * c.length_m / strip.length_m)));
  return std::make_unique<RigidTerrain>(c, bodies, contact);
}
}  // namespace

WongReeceTerrain::WongReeceTerrain(const WongReeceConfig& c, const RigidTerrainConfig& strip,
                                   const std::vector<TerrainBody>& bodies, const WheelContactConfig& contact)
    : config_(c),
      soil_(c.resolvedSoil()),
      bodies_(bodies),
      strip_(stripBefore(strip, c.x_start_m, bodies, contact)) {
  if (bodies_.empty()) throw Error("a Wong-Reece terrain needs at least one body");
  rut_nx_ = int(std::max(1.0, std::ceil(config_.length_m / config_.rut_cell_m)));
  rut_ny_ = int(std::max(1.0, std::ceil(config_.width_m / config_.rut_cell_m)));
  reset();
}

void WongReeceTerrain::reset() {
  if (strip_) strip_->reset();
  rut_z_.assign(std::size_t(rut_nx_) * std::size_t(rut_ny_), config_.surface_z_m);
  last_.assign(bodies_.size(), WongReeceForces());
}

void WongReeceTerrain::saveState(ByteWriter& w) const {
  if (strip_) strip_->saveState(w);
  writeVector(w, rut_z_);
  for (const WongReeceForces& f : last_) w.raw(&f, sizeof f);
}

void WongReeceTerrain::restoreState(ByteReader& r) {
  if (strip_) strip_->restoreState(r);
  std::vector<double> rut = readVector<double>(r);
  if (rut.size() != rut_z_.size())
    throw Error("a rut of " + std::to_string(rut.size()) + " cells, not " + std::to_string(rut_z_.size()));
  for (double z : rut)
    if (!std::isfinite(z)) throw Error("a rut depth that is not finite");
  std::vector<WongReeceForces> last(bodies_.size());
  for (WongReeceForces& f : last) r.raw(&f, sizeof f);
  rut_z_ = std::move(rut);
  last_ = std::move(last);
}

bool WongReeceTerrain::overSoil(double x, double y) const {
  return x >= config_.x_start_m && x <= config_.x_start_m + config_.length_m &&
         std::abs(y) <= 0.5 * config_.width_m;
}

double WongReeceTerrain::surfaceHeight(double x, double y) const {
  if (overSoil(x, y)) return config_.surface_z_m;
  return strip_ ? strip_->surfaceHeight(x, y) : std::numeric_limits<double>::quiet_NaN();
}

double WongReeceTerrain::stableTimeStep(const std::vector<double>& loads_n) const {
  checkBodyCount(loads_n.size(), "loads");
  double dt = strip_ ? strip_->stableTimeStep(loads_n) : INFINITY;
  for (std::size_t k = 0; k < bodies_.size(); ++k) dt = std::min(dt, stableTimeStep(bodies_[k], loads_n[k]));
  return dt;
}

double WongReeceTerrain::stableTimeStep(const TerrainBody& body, double load) const {
  const double r = body.wheel.radius_m, b = body.wheel.width_m, mass = body.vertical_mass_kg;
  double z0 = 0.0;
  try {
    z0 = wongReeceSinkage(soil_, r, b, load, 0.0, false, config_.max_sinkage_fraction,
                          config_.quadrature_points);
  } catch (const Error& e) {
    throw ConfigError(
        {std::string("terrain.wong_reece: ") + e.what() +
         " (raise max_sinkage_fraction, or use a wider or larger wheel, a smaller load, a firmer soil)"});
  }
  double dt = INFINITY;
  if (z0 > 0.0 && mass > 0.0) {
    const double dz = 0.01 * z0;
    const double k =
        (wongReeceForces(soil_, r, b, z0 + dz, 0.0, false, config_.quadrature_points).vertical_n -
         wongReeceForces(soil_, r, b, z0 - dz, 0.0, false, config_.quadrature_points).vertical_n) /
        (2.0 * dz);
    // Twenty steps per period of the wheel bouncing on the soil's stiffness at its static sinkage.
    if (k > 0.0) dt = 2.0 * M_PI * std::sqrt(mass / k) / 20.0;
  }
  return dt;
}

void WongReeceTerrain::step(const std::vector<WheelKinematics>& bodies, double dt,
                            std::vector<TerrainForces>& forces) {
  checkBodyCount(bodies.size(), "kinematics");
  if (strip_)
    strip_->step(bodies, dt, forces);
  else
    forces.assign(bodies.size(), TerrainForces());
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const Eigen::Vector3d c = bodies[k].pose.translation();
    soilContact(k, bodies[k], forces[k]);
    forces[k].sinkage_m = wheelSinkage(surfaceHeight(c.x(), c.y()), bodies_[k].wheel.radius_m, bodies[k]);
  }
}

void WongReeceTerrain::soilContact(std::size_t k, const WheelKinematics& wheel, TerrainForces& out) {
  WongReeceForces& last = last_[k];
  last = WongReeceForces();
  const Eigen::Vector3d c = wheel.pose.translation();
  if (!overSoil(c.x(), c.y())) return;
  const WheelGeometry& g = bodies_[k].wheel;
  const WheelHeading hub = wheelHeading(wheel.pose.linear());
  if (!hub.upright)
    throw SimulationError("wong_reece: the axle of wheel '" + g.link_name +
                          "' stands vertical: the rigid-wheel model needs a wheel rolling on the soil");
  const double r = g.radius_m, b = g.width_m;
  const double lowest = lowestRimZ(r, wheel);
  const double z = config_.surface_z_m - lowest;
  if (z <= 0.0) return;
  std::ostringstream why;
  const std::string wheel_name = bodies_.size() > 1 ? " under wheel '" + g.link_name + "'" : "";
  if (z > config_.max_sinkage_fraction * r) {
    why << "wong_reece: sinkage " << z << " m at x = " << c.x() << " m" << wheel_name
        << " exceeds max_sinkage_fraction " << config_.max_sinkage_fraction << " of the radius " << r
        << " m: the soil does not carry the load there and the rigid-wheel model stops holding";
    throw SimulationError(why.str());
  }
  const double u = wheel.angular_velocity.dot(hub.axle) * r, v = wheel.linear_velocity.dot(hub.forward);
  const bool moving = std::abs(u) > 1e-9 || std::abs(v) > 1e-9;
  double s = 0.0;
  if (moving) {
    s = u > 0.0 ? 1.0 - v / u : -INFINITY;
    if (!(s >= -1e-9 && s <= 1.0)) {
      why << "wong_reece: slip " << s << wheel_name << " (r w = " << u << " m/s, v = " << v
          << " m/s) is outside [0, 1]: this is the driven-wheel model (no braked, towed or reversed wheel)";
      throw SimulationError(why.str());
    }
    s = std::clamp(s, 0.0, 1.0 - 1e-12);
  }
  last = wongReeceForces(soil_, r, b, z, s, moving, config_.quadrature_points);
  // The soil's reaction, damped against the body's vertical mass on its local stiffness
  // (W grows about as z^(n + 1/2)), so the body settles where W(z) = load.
  const double k_soil = (soil_.n + 0.5) * last.vertical_n / z;
  const double damping =
      2.0 * config_.damping_ratio * std::sqrt(std::max(0.0, k_soil) * bodies_[k].vertical_mass_kg);
  const double fz = std::max(0.0, last.vertical_n - damping * wheel.linear_velocity.z());
  out.force_n += last.drawbar_pull_n * hub.forward + Eigen::Vector3d(0.0, 0.0, fz);
  out.torque_nm -= last.torque_nm * hub.axle;
  out.gross_traction_n += last.gross_traction_n;
  out.resistance_n += last.resistance_n;
  out.contacts += 1;
  cutRut(c, hub.axle, b, lowest);
}

void WongReeceTerrain::cutRut(const Eigen::Vector3d& centre, const Eigen::Vector3d& axle, double width,
                              double lowest) {
  const double cell = config_.rut_cell_m, y0 = -0.5 * config_.width_m;
  // Points across the width at most half a cell apart (the axle's ends included).
  const int points = std::max(2, int(std::ceil(2.0 * width / cell)) + 1);
  for (int k = 0; k < points; ++k) {
    const Eigen::Vector3d q = centre + (width * (double(k) / (points - 1) - 0.5)) * axle;
    if (!overSoil(q.x(), q.y())) continue;
    const int ix = std::min(rut_nx_ - 1, int((q.x() - config_.x_start_m) / cell));
    const int iy = std::clamp(int((q.y() - y0) / cell), 0, rut_ny_ - 1);
    double& z = rut_z_[std::size_t(ix) * std::size_t(rut_ny_) + std::size_t(iy)];
    z = std::min(z, lowest);
  }
}

void WongReeceTerrain::samplePoints(std::vector<TerrainPoint>& out) const {
  if (strip_) strip_->samplePoints(out);
  const double cell = config_.rut_cell_m;
  for (int ix = 0; ix < rut_nx_; ++ix)
    for (int iy = 0; iy < rut_ny_; ++iy) {
      const double x = config_.x_start_m + (ix + 0.5) * cell;
      const double y = std::min(-0.5 * config_.width_m + (iy + 0.5) * cell, 0.5 * config_.width_m);
      const double z = rut_z_[std::size_t(ix) * std::size_t(rut_ny_) + std::size_t(iy)];
      out.push_back({Eigen::Vector3f(float(x), float(y), float(z)), 0.0f, Eigen::Vector3f::Zero()});
    }
}

}  // namespace core
}  // namespace fedem_terramechanics
