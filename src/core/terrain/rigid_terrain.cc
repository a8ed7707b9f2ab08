#include "fedem_terramechanics/core/terrain/rigid_terrain.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fedem_terramechanics {
namespace core {

RigidTerrain::RigidTerrain(const RigidTerrainConfig& c, const std::vector<TerrainBody>& bodies,
                           const WheelContactConfig& contact)
    : config_(c),
      surface_("hard_terrain",
               makeRectangleMesh(c.x_start_m, c.x_start_m + c.length_m, -0.5 * c.width_m, 0.5 * c.width_m,
                                 c.surface_z_m, c.cells_x, c.cells_y),
               0),
      law_(ContactLaw::make(contact.material, c.material, contact.terrain_contact)) {
  if (bodies.empty()) throw Error("a rigid terrain needs at least one body");
  for (const TerrainBody& b : bodies) {
    const double probe_r = b.mesh_probe_radius_m > 0.0 ? b.mesh_probe_radius_m : contact.mesh_probe_radius_m;
    bodies_.push_back({makeWheelProbes(b.wheel, contact.contact_slices, probe_r),
                       b.vertical_mass_kg,
                       b.wheel.radius_m,
                       {}});
    bodies_.back().history.resize(bodies_.back().probes.size());
  }
}

void RigidTerrain::reset() {
  for (Body& b : bodies_) b.history.clear();
}

// (One history per body, in order: a one-body terrain's state is that of its only body.)
void RigidTerrain::saveState(ByteWriter& w) const {
  for (const Body& b : bodies_) writeSurfaceHistory(w, b.history);
}

void RigidTerrain::restoreState(ByteReader& r) {
  std::vector<SurfaceHistory> read;
  for (const Body& b : bodies_) {
    read.push_back(readSurfaceHistory(r, b.probes.size(), "probe"));
    if (read.back().size() == 0) read.back().resize(b.probes.size());
  }
  for (std::size_t k = 0; k < bodies_.size(); ++k) bodies_[k].history = std::move(read[k]);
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

void RigidTerrain::step(const std::vector<WheelKinematics>& bodies, double dt,
                        std::vector<TerrainForces>& forces) {
  checkBodyCount(bodies.size(), "kinematics");
  forces.resize(bodies_.size());
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    forces[k] = stepBody(bodies_[k], bodies[k], dt);
    const Eigen::Vector3d c = bodies[k].pose.translation();
    forces[k].sinkage_m = wheelSinkage(surfaceHeight(c.x(), c.y()), bodies_[k].radius_m, bodies[k]);
  }
}

TerrainForces RigidTerrain::stepBody(Body& body, const WheelKinematics& wheel, double dt) {
  const std::vector<ContactProbe>& probes = body.probes;
  SurfaceHistory& history = body.history;
  TerrainForces out;
  const Eigen::Vector3d centre = wheel.pose.translation();
  // Gather every probe's hits first: the wheel's mass is shared among the contacts of this step.
  struct Pending {
    std::size_t probe;
    SurfaceHit hit;
  };
  thread_local std::vector<Pending> pending;
  pending.clear();
  for (std::size_t p = 0; p < probes.size(); ++p) {
    hits_.clear();
    surface_.findContacts(wheel.pose * probes[p].centre_wheel_m, probes[p].radius_m, hits_);
    for (const auto& h : hits_) pending.push_back({p, h});
  }
  const double mass = body.vertical_mass_kg;
  const Eigen::Vector3d ahead = wheelHeading(wheel.pose.linear()).forward;
  const double m_eff = pending.empty() ? mass : mass / double(pending.size());
  thread_local std::vector<SurfaceContactState> current;
  std::size_t k = 0;
  for (std::size_t p = 0; p < probes.size(); ++p) {
    current.clear();
    const double r = probes[p].radius_m;
    for (; k < pending.size() && pending[k].probe == p; ++k) {
      const SurfaceHit& h = pending[k].hit;
      const Eigen::Vector3d v_wheel = wheel.linear_velocity + wheel.angular_velocity.cross(h.point - centre);
      const Eigen::Vector3d v_rel = v_wheel - surface_.velocityAt(h.point);
      Eigen::Vector3d shear = history.recall(p, 0, h.point, 0.5 * r);
      const ContactForce cf = evaluateHertzMindlin(law_, r, m_eff, h.overlap_m, h.normal, v_rel, shear, dt);
      current.push_back({h.point, shear, Eigen::Vector3d::Zero(), 0});
      out.force_n += cf.force_on_j;
      out.torque_nm += (h.point - centre).cross(cf.force_on_j);
      const double along = cf.force_on_j.dot(ahead);
      if (along > 0.0)
        out.gross_traction_n += along;
      else
        out.resistance_n += along;
      out.max_overlap_fraction = std::max(out.max_overlap_fraction, h.overlap_m / r);
      ++out.contacts;
    }
    history.store(p, current);
  }
  return out;
}

double RigidTerrain::stableTimeStep(const std::vector<double>& loads_n) const {
  checkBodyCount(loads_n.size(), "loads");
  double dt = INFINITY;
  for (std::size_t k = 0; k < bodies_.size(); ++k) dt = std::min(dt, stableTimeStep(bodies_[k], loads_n[k]));
  return dt;
}

double RigidTerrain::stableTimeStep(const Body& body, double load_n) const {
  const double vertical_mass_kg = body.vertical_mass_kg;
  // Probes that share the load when resting: those whose centre is within 10 degrees of the bottom.
  int sharing = 0;
  double r = INFINITY;
  for (const auto& p : body.probes) {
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
