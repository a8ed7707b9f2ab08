#include "fedem_terramechanics/core/rig/wheel_simulation.h"

#include <cmath>
#include <sstream>

#include "fedem_terramechanics/core/rig/wheel_metrics.h"
#include "fedem_terramechanics/core/terrain/terrain_factory.h"

namespace fedem_terramechanics {
namespace core {

const char* rigPhaseName(RigPhase phase) {
  switch (phase) {
    case RigPhase::kLowering:
      return "lowering";
    case RigPhase::kLoading:
      return "loading";
    case RigPhase::kDriving:
      return "driving";
  }
  return "?";
}

namespace {
double verticalMassOf(const SceneConfig& s) {
  return s.rig.vertical_mass_kg > 0.0 ? s.rig.vertical_mass_kg : s.rig.vertical_load_n / kGravity_m_s2;
}
}  // namespace

WheelSimulation::WheelSimulation(const SceneConfig& scene, const WheelGeometry& wheel)
    : scene_(scene), wheel_(wheel) {
  scene_.validate();
  wheel_.validate();
  // The probe radius resolved once: makeTerrain takes a given (non-zero) radius as it is.
  probe_radius_m_ = resolvedProbeRadius(scene_, wheel_);
  SceneConfig resolved = scene_;
  resolved.wheel.mesh_probe_radius_m = probe_radius_m_;
  terrain_ = makeTerrain(resolved, wheel_, verticalMassOf(scene_));
  init();
}

WheelSimulation::WheelSimulation(const SceneConfig& scene, const WheelGeometry& wheel,
                                 std::unique_ptr<Terrain> terrain)
    : scene_(scene), wheel_(wheel), terrain_(std::move(terrain)) {
  scene_.validate();
  wheel_.validate();
  if (!terrain_) throw Error("WheelSimulation: no terrain");
  if (terrain_->bodyCount() != 1)
    throw Error("WheelSimulation: the rig drives one wheel; the terrain carries " +
                std::to_string(terrain_->bodyCount()));
  probe_radius_m_ = scene_.wheel.mesh_probe_radius_m;
  init();
}

void WheelSimulation::init() {
  vertical_mass_kg_ = verticalMassOf(scene_);
  carriage_mass_kg_ = scene_.rig.carriage_mass_kg > 0.0 ? scene_.rig.carriage_mass_kg : vertical_mass_kg_;
  stable_dt_ = checkedStableTimeStep(*terrain_, scene_, {scene_.rig.vertical_load_n});
  reset();
}

WheelSimulation::~WheelSimulation() = default;

void WheelSimulation::reset() {
  terrain_->reset();
  state_ = RigState{};
  state_.x_m = scene_.rig.initial_x_m;
  const double y = scene_.rig.lane_y_m;
  const double h = terrain_->surfaceHeight(state_.x_m, y);
  if (!std::isfinite(h)) {
    std::ostringstream s;
    s << "rig.initial_x_m = " << state_.x_m << ", rig.lane_y_m = " << y << " is not over the terrain";
    throw ConfigError({s.str()});
  }
  // Lowered from above the highest thing under the wheel (a grain may stand above the datum).
  const double under = terrain_->highestPointUnder(state_.x_m, y, wheel_.radius_m, 0.5 * wheel_.width_m);
  state_.z_m =
      std::max(h, std::isfinite(under) ? under : h) + wheel_.radius_m + scene_.rig.initial_clearance_m;
  report_ = WheelReport{};
  updateReport(TerrainForces{});
}

void WheelSimulation::setCommand(const RigCommand& c) {
  if (!std::isfinite(c.angular_velocity_rad_s) ||
      std::abs(c.angular_velocity_rad_s) > scene_.rig.max_angular_velocity_rad_s) {
    std::ostringstream s;
    s << "angular velocity command " << c.angular_velocity_rad_s << " rad/s not in [-"
      << scene_.rig.max_angular_velocity_rad_s << ", " << scene_.rig.max_angular_velocity_rad_s << "]";
    throw Error(s.str());
  }
  if (!std::isfinite(c.linear_velocity_m_s) ||
      std::abs(c.linear_velocity_m_s) > scene_.rig.max_linear_velocity_m_s) {
    std::ostringstream s;
    s << "linear velocity command " << c.linear_velocity_m_s << " m/s not in [-"
      << scene_.rig.max_linear_velocity_m_s << ", " << scene_.rig.max_linear_velocity_m_s << "]";
    throw Error(s.str());
  }
  state_.command = c;
}

void WheelSimulation::restore(const RigState& s, const WheelReport& report) {
  const double v[] = {s.time_s,         s.x_m,         s.z_m,          s.vx_m_s, s.vz_m_s,
                      s.spin_angle_rad, s.omega_rad_s, s.phase_start_s};
  for (double x : v)
    if (!std::isfinite(x)) throw Error("rig state has a non-finite value");
  state_ = s;
  report_ = report;
}

WheelKinematics WheelSimulation::kinematicsOf(const RigState& s) const {
  WheelKinematics k;
  k.pose = Eigen::Translation3d(s.x_m, scene_.rig.lane_y_m, s.z_m) *
           Eigen::AngleAxisd(s.spin_angle_rad, Eigen::Vector3d::UnitY());
  k.linear_velocity = Eigen::Vector3d(s.vx_m_s, 0.0, s.vz_m_s);
  k.angular_velocity = Eigen::Vector3d(0.0, s.omega_rad_s, 0.0);
  return k;
}

void WheelSimulation::step() {
  const double dt = scene_.integrator.time_step_s;
  const RigConfig& rig = scene_.rig;
  const TerrainForces f = terrain_->step(kinematicsOf(state_), dt);
  RigState n = state_;
  const double since = state_.time_s - state_.phase_start_s;
  switch (state_.phase) {
    case RigPhase::kLowering:
      n.vz_m_s = -rig.approach_speed_m_s;
      if (f.contacts > 0) {
        n.phase = RigPhase::kLoading;
        n.phase_start_s = state_.time_s;
      }
      break;
    case RigPhase::kLoading: {
      const double ramp = rig.load_ramp_time_s > 0.0 ? std::min(1.0, since / rig.load_ramp_time_s) : 1.0;
      const double a = (f.force_n.z() - ramp * rig.vertical_load_n) / vertical_mass_kg_ -
                       rig.settle_damping_rate_per_s * state_.vz_m_s;
      n.vz_m_s += a * dt;
      if (since >= rig.load_ramp_time_s + rig.settle_time_s) {
        n.phase = RigPhase::kDriving;
        n.phase_start_s = state_.time_s;
      }
      break;
    }
    case RigPhase::kDriving:
      n.vz_m_s += (f.force_n.z() - rig.vertical_load_n) / vertical_mass_kg_ * dt;
      break;
  }
  if (state_.phase == RigPhase::kDriving) {
    n.omega_rad_s = state_.command.angular_velocity_rad_s;
    if (rig.mode == RigMode::kSlip)
      n.vx_m_s = state_.command.linear_velocity_m_s;
    else
      n.vx_m_s += (f.force_n.x() - rig.towing_load_n) / carriage_mass_kg_ * dt;
  } else {
    n.omega_rad_s = 0.0;
    n.vx_m_s = 0.0;
  }
  n.z_m += n.vz_m_s * dt;
  n.x_m += n.vx_m_s * dt;
  n.spin_angle_rad = std::remainder(n.spin_angle_rad + n.omega_rad_s * dt, 2.0 * M_PI);
  n.time_s = state_.time_s + dt;
  ++n.step;
  check(n, f);
  state_ = n;
  updateReport(f);
}

void WheelSimulation::advanceTo(double time_s) {
  const double dt = scene_.integrator.time_step_s;
  while (state_.time_s + 0.5 * dt < time_s) step();
}

void WheelSimulation::check(const RigState& n, const TerrainForces& f) const {
  std::ostringstream s;
  s << "at t = " << state_.time_s << " s (step " << state_.step << "): ";
  const double values[] = {n.x_m,         n.z_m,         n.vx_m_s,        n.vz_m_s,        f.force_n.x(),
                           f.force_n.y(), f.force_n.z(), f.torque_nm.x(), f.torque_nm.y(), f.torque_nm.z()};
  for (double v : values)
    if (!std::isfinite(v))
      throw SimulationError(s.str() + "non-finite wheel state or terrain force (diverged)");
  const double speed = std::hypot(n.vx_m_s, n.vz_m_s);
  if (speed > scene_.guards.max_speed_m_s) {
    s << "wheel speed " << speed << " m/s exceeds guards.max_speed_m_s = " << scene_.guards.max_speed_m_s;
    throw SimulationError(s.str());
  }
  if (f.max_overlap_fraction > scene_.guards.max_overlap_fraction) {
    s << "contact overlap " << f.max_overlap_fraction
      << " of the radius exceeds guards.max_overlap_fraction = " << scene_.guards.max_overlap_fraction;
    throw SimulationError(s.str());
  }
  if (!std::isfinite(terrain_->surfaceHeight(n.x_m, scene_.rig.lane_y_m))) {
    s << "the wheel centre left the terrain at x = " << n.x_m << " m";
    throw SimulationError(s.str());
  }
}

void WheelSimulation::updateReport(const TerrainForces& f) {
  WheelReport& r = report_;
  r.time_s = state_.time_s;
  r.phase = state_.phase;
  r.omega_rad_s = state_.omega_rad_s;
  r.v_m_s = state_.vx_m_s;
  r.slip = slipRatio(wheel_.radius_m, state_.omega_rad_s, state_.vx_m_s);
  r.gross_traction_n = f.gross_traction_n;
  r.resistance_n = f.resistance_n;
  r.drawbar_pull_n = f.gross_traction_n - std::abs(f.resistance_n);
  r.normal_force_n = f.force_n.z();
  r.driving_torque_nm = -f.torque_nm.y();
  r.contacts = f.contacts;
  r.position_m = Eigen::Vector3d(state_.x_m, scene_.rig.lane_y_m, state_.z_m);
  r.force_n = f.force_n;
  r.torque_nm = f.torque_nm;
  r.sinkage_m = wheelSinkage(terrain_->surfaceHeight(state_.x_m, scene_.rig.lane_y_m), wheel_.radius_m,
                             kinematicsOf(state_));
}

double WheelSimulation::kineticEnergy() const {
  const double rig = 0.5 * vertical_mass_kg_ * state_.vz_m_s * state_.vz_m_s +
                     0.5 * carriage_mass_kg_ * state_.vx_m_s * state_.vx_m_s +
                     0.5 * wheel_.inertia_diagonal_kg_m2.y() * state_.omega_rad_s * state_.omega_rad_s;
  return rig + terrain_->kineticEnergy();
}

}  // namespace core
}  // namespace fedem_terramechanics
