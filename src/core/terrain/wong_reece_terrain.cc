#include "fedem_terramechanics/core/terrain/wong_reece_terrain.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace fedem_terramechanics {
namespace core {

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
  r.require(rut_cell_m > 0.0 && rut_cell_m <= length_m, path + ".rut_cell_m", rut_cell_m, "(0, length_m]");
}

namespace {
std::unique_ptr<RigidTerrain> stripBefore(const RigidTerrainConfig& strip, double soil_start,
                                          const WheelGeometry& wheel, const WheelContactConfig& contact,
                                          double mass) {
  RigidTerrainConfig c = strip;
  c.length_m = std::min(c.length_m, soil_start - c.x_start_m);
  if (!(c.length_m > 0.0)) return nullptr;
  c.cells_x = std::max(1, int(std::lround(strip.cells_x * c.length_m / strip.length_m)));
  return std::make_unique<RigidTerrain>(c, wheel, contact, mass);
}
}  // namespace

WongReeceTerrain::WongReeceTerrain(const WongReeceConfig& c, const RigidTerrainConfig& strip,
                                   const WheelGeometry& wheel, const WheelContactConfig& contact, double mass)
    : config_(c),
      soil_(c.resolvedSoil()),
      wheel_(wheel),
      strip_(stripBefore(strip, c.x_start_m, wheel, contact, mass)),
      vertical_mass_kg_(mass) {
  reset();
}

void WongReeceTerrain::reset() {
  if (strip_) strip_->reset();
  rut_z_.assign(std::size_t(std::max(1.0, std::ceil(config_.length_m / config_.rut_cell_m))),
                config_.surface_z_m);
  last_ = WongReeceForces();
}

void WongReeceTerrain::saveState(ByteWriter& w) const {
  if (strip_) strip_->saveState(w);
  writeVector(w, rut_z_);
  w.raw(&last_, sizeof last_);
}

void WongReeceTerrain::restoreState(ByteReader& r) {
  if (strip_) strip_->restoreState(r);
  std::vector<double> rut = readVector<double>(r);
  if (rut.size() != rut_z_.size())
    throw Error("a rut of " + std::to_string(rut.size()) + " cells, not " + std::to_string(rut_z_.size()));
  for (double z : rut)
    if (!std::isfinite(z)) throw Error("a rut depth that is not finite");
  rut_z_ = std::move(rut);
  r.raw(&last_, sizeof last_);
}

bool WongReeceTerrain::overSoil(double x, double y) const {
  return x >= config_.x_start_m && x <= config_.x_start_m + config_.length_m &&
         std::abs(y) <= 0.5 * config_.width_m;
}

double WongReeceTerrain::surfaceHeight(double x, double y) const {
  if (overSoil(x, y)) return config_.surface_z_m;
  return strip_ ? strip_->surfaceHeight(x, y) : std::numeric_limits<double>::quiet_NaN();
}

double WongReeceTerrain::stableTimeStep(double load, double mass) const {
  const double r = wheel_.radius_m, b = wheel_.width_m;
  double z0 = 0.0;
  try {
    z0 = wongReeceSinkage(soil_, r, b, load, 0.0, false, config_.max_sinkage_fraction,
                          config_.quadrature_points);
  } catch (const Error& e) {
    throw ConfigError(
        {std::string("terrain.wong_reece: ") + e.what() +
         " (raise max_sinkage_fraction, or use a wider or larger wheel, a smaller load, a firmer soil)"});
  }
  double dt = strip_ ? strip_->stableTimeStep(load, mass) : INFINITY;
  if (z0 > 0.0 && mass > 0.0) {
    const double dz = 0.01 * z0;
    const double k =
        (wongReeceForces(soil_, r, b, z0 + dz, 0.0, false, config_.quadrature_points).vertical_n -
         wongReeceForces(soil_, r, b, z0 - dz, 0.0, false, config_.quadrature_points).vertical_n) /
        (2.0 * dz);
    // Twenty steps per period of the wheel bouncing on the soil's stiffness at its static sinkage.
    if (k > 0.0) dt = std::min(dt, 2.0 * M_PI * std::sqrt(mass / k) / 20.0);
  }
  return dt;
}

TerrainForces WongReeceTerrain::step(const WheelKinematics& wheel, double dt) {
  TerrainForces out = strip_ ? strip_->step(wheel, dt) : TerrainForces();
  last_ = WongReeceForces();
  const Eigen::Vector3d c = wheel.pose.translation();
  if (!overSoil(c.x(), c.y())) return out;
  const double r = wheel_.radius_m, b = wheel_.width_m;
  const double lowest = c.z() - r;
  const double z = config_.surface_z_m - lowest;
  const std::size_t cell =
      std::min(rut_z_.size() - 1, std::size_t((c.x() - config_.x_start_m) / config_.rut_cell_m));
  if (z <= 0.0) return out;
  std::ostringstream why;
  if (z > config_.max_sinkage_fraction * r) {
    why << "wong_reece: sinkage " << z << " m at x = " << c.x() << " m exceeds max_sinkage_fraction "
        << config_.max_sinkage_fraction << " of the radius " << r
        << " m: the soil does not carry the load there and the rigid-wheel model stops holding";
    throw SimulationError(why.str());
  }
  const double u = wheel.angular_velocity.y() * r, v = wheel.linear_velocity.x();
  const bool moving = std::abs(u) > 1e-9 || std::abs(v) > 1e-9;
  double s = 0.0;
  if (moving) {
    s = u > 0.0 ? 1.0 - v / u : -INFINITY;
    if (!(s >= -1e-9 && s <= 1.0)) {
      why << "wong_reece: slip " << s << " (r w = " << u << " m/s, v = " << v
          << " m/s) is outside [0, 1]: this is the driven-wheel model (no braked, towed or reversed wheel)";
      throw SimulationError(why.str());
    }
    s = std::clamp(s, 0.0, 1.0 - 1e-12);
  }
  last_ = wongReeceForces(soil_, r, b, z, s, moving, config_.quadrature_points);
  // The soil's reaction, damped against the rig's vertical mass on its local stiffness
  // (W grows about as z^(n + 1/2)), so the rig settles where W(z) = load.
  const double k = (soil_.n + 0.5) * last_.vertical_n / z;
  const double damping = 2.0 * config_.damping_ratio * std::sqrt(std::max(0.0, k) * vertical_mass_kg_);
  const double fz = std::max(0.0, last_.vertical_n - damping * wheel.linear_velocity.z());
  out.force_n += Eigen::Vector3d(last_.drawbar_pull_n, 0.0, fz);
  out.torque_nm.y() -= last_.torque_nm;
  out.gross_traction_n += last_.gross_traction_n;
  out.resistance_n += last_.resistance_n;
  out.contacts += 1;
  rut_z_[cell] = std::min(rut_z_[cell], lowest);
  return out;
}

void WongReeceTerrain::samplePoints(std::vector<TerrainPoint>& out) const {
  if (strip_) strip_->samplePoints(out);
  const int ny = 7;
  for (std::size_t i = 0; i < rut_z_.size(); ++i) {
    const double x = config_.x_start_m + (double(i) + 0.5) * config_.rut_cell_m;
    for (int k = 0; k < ny; ++k) {
      const double y = config_.width_m * (double(k) / (ny - 1) - 0.5);
      const double zt = std::abs(y) <= 0.5 * wheel_.width_m ? rut_z_[i] : config_.surface_z_m;
      out.push_back({Eigen::Vector3f(float(x), float(y), float(zt)), 0.0f, Eigen::Vector3f::Zero()});
    }
  }
}

}  // namespace core
}  // namespace fedem_terramechanics
