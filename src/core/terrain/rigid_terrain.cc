#include "fedem_terramechanics/core/terrain/rigid_terrain.h"

#include <cmath>
#include <limits>

namespace fedem_terramechanics {
namespace core {

RigidTerrain::RigidTerrain(const RigidTerrainConfig& c, const WheelGeometry& wheel,
                           const WheelContactConfig& contact, double probe_mass_kg)
    : config_(c),
      surface_("hard_terrain",
               makeRectangleMesh(c.x_start_m, c.x_start_m + c.length_m, -0.5 * c.width_m, 0.5 * c.width_m,
                                 c.surface_z_m, c.cells_x, c.cells_y),
               0),
      probes_(makeWheelProbes(wheel, contact.contact_slices, contact.mesh_probe_radius_m)),
      law_(ContactLaw::make(contact.material, c.material, contact.terrain_contact)),
      probe_mass_kg_(probe_mass_kg) {
  history_.resize(probes_.size());
}

void RigidTerrain::reset() { history_.clear(); }

void RigidTerrain::saveState(ByteWriter& w) const { writeSurfaceHistory(w, history_); }

void RigidTerrain::restoreState(ByteReader& r) {
  SurfaceHistory h = readSurfaceHistory(r, probes_.size(), "probe");
  if (h.size() == 0) h.resize(probes_.size());
  history_ = std::move(h);
}

void RigidTerrain::samplePoints(std::vector<TerrainPoint>& out) const {
  for (const auto& v : surface_.mesh().vertices)
    out.push_back({(surface_.pose() * v).cast<float>(), 0.0f, Eigen::Vector3f::Zero()});
}

double RigidTerrain::surfaceHeight(double x, double y) const {
  if (x < config_.x_start_m || x > config_.x_start_m + config_.length_m ||
      std::abs(y) > 0.5 * config_.width_m)
    return std::numeric_limits<double>::quiet_NaN();
  return config_.surface_z_m;
}

TerrainForces RigidTerrain::step(const WheelKinematics& wheel, double dt) {
  TerrainForces out;
  const Eigen::Vector3d centre = wheel.pose.translation();
  // Gather every probe's hits first: the wheel's mass is shared among the contacts of this step.
  struct Pending {
    std::size_t probe;
    SurfaceHit hit;
  };
  thread_local std::vector<Pending> pending;
  pending.clear();
  for (std::size_t p = 0; p < probes_.size(); ++p) {
    hits_.clear();
    surface_.findContacts(wheel.pose * probes_[p].centre_wheel_m, probes_[p].radius_m, hits_);
    for (const auto& h : hits_) pending.push_back({p, h});
  }
  const double m_eff = pending.empty() ? probe_mass_kg_ : probe_mass_kg_ / double(pending.size());
  thread_local std::vector<SurfaceContactState> current;
  std::size_t k = 0;
  for (std::size_t p = 0; p < probes_.size(); ++p) {
    current.clear();
    const double r = probes_[p].radius_m;
    for (; k < pending.size() && pending[k].probe == p; ++k) {
      const SurfaceHit& h = pending[k].hit;
      const Eigen::Vector3d v_wheel = wheel.linear_velocity + wheel.angular_velocity.cross(h.point - centre);
      const Eigen::Vector3d v_rel = v_wheel - surface_.velocityAt(h.point);
      Eigen::Vector3d shear = history_.recall(p, 0, h.point, 0.5 * r);
      const ContactForce cf = evaluateHertzMindlin(law_, r, m_eff, h.overlap_m, h.normal, v_rel, shear, dt);
      current.push_back({h.point, shear, Eigen::Vector3d::Zero(), 0});
      out.force_n += cf.force_on_j;
      out.torque_nm += (h.point - centre).cross(cf.force_on_j);
      if (cf.force_on_j.x() > 0.0)
        out.gross_traction_n += cf.force_on_j.x();
      else
        out.resistance_n += cf.force_on_j.x();
      out.max_overlap_fraction = std::max(out.max_overlap_fraction, h.overlap_m / r);
      ++out.contacts;
    }
    history_.store(p, current);
  }
  return out;
}

double RigidTerrain::stableTimeStep(double load_n, double vertical_mass_kg) const {
  // Probes that share the load when resting: those whose centre is within 10 degrees of the bottom.
  int sharing = 0;
  double r = INFINITY;
  for (const auto& p : probes_) {
    const double rho = std::hypot(p.centre_wheel_m.x(), p.centre_wheel_m.z());
    if (rho < 1e-12 || std::abs(std::atan2(p.centre_wheel_m.x(), -p.centre_wheel_m.z())) < M_PI / 18) {
      ++sharing;
      r = std::min(r, p.radius_m);
    }
  }
  if (sharing == 0) return INFINITY;
  // Hertz: F = (4/3) E* sqrt(R) d^1.5, dF/dd = 2 E* sqrt(R d); the rig mass on n such springs.
  const double f = load_n / sharing;
  const double d = std::pow(3.0 * f / (4.0 * law_.e_star_pa * std::sqrt(r)), 2.0 / 3.0);
  const double k_total = sharing * 2.0 * law_.e_star_pa * std::sqrt(r * d);
  const double period = 2.0 * M_PI * std::sqrt(vertical_mass_kg / k_total);
  double dt = period / 20.0;  // at least 20 steps per contact oscillation
  // Explicit dashpots need c dt < 2 (the rate model's c is per unit mass).
  if (law_.damping_model == DampingModel::kMassProportionalRate) {
    const double c = std::max(law_.normal_rate_per_s, law_.tangential_rate_per_s);
    if (c > 0.0) dt = std::min(dt, 1.0 / c);
  }
  return dt;
}

}  // namespace core
}  // namespace fedem_terramechanics
