#include "fedem_terramechanics/core/dem_system.h"

#include <algorithm>

namespace fedem_terramechanics {
namespace core {

DemSystem::DemSystem(const DemConfig& c)
    : config_(c),
      particle_law_(ContactLaw::make(c.particle_material, c.particle_material, c.particle_contact)),
      neighbors_(c.skin_m) {}

int DemSystem::addSurface(std::shared_ptr<MeshSurface> s, const Material& m, const ContactPairParams& c,
                          const Eigen::Vector3d& ref) {
  DemSurface d;
  d.surface = std::move(s);
  d.law = ContactLaw::make(config_.particle_material, m, c);
  d.reference_point = ref;
  surfaces_.push_back(d);
  return int(surfaces_.size()) - 1;
}

void DemSystem::rebuildNeighbors() {
  // Keep the springs of pairs that stay in the list (particles are not reordered: index = identity).
  const NeighborList old = neighbors_;
  const std::vector<Eigen::Vector3d> old_shear = pair_shear_;
  neighbors_.build(particles_);
  pair_shear_.assign(neighbors_.pairCount(), Eigen::Vector3d::Zero());
  if (old_shear.empty()) return;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    int ko = old.begin(i);
    const int ko_end = old.begin(i + 1);
    for (int k = neighbors_.begin(i); k < neighbors_.begin(i + 1); ++k) {
      const int j = neighbors_.neighbor(k);
      while (ko < ko_end && old.neighbor(ko) < j) ++ko;  // both lists are sorted by j
      if (ko < ko_end && old.neighbor(ko) == j) pair_shear_[k] = old_shear[ko];
    }
  }
}

void DemSystem::computeForces() {
  Particles& p = particles_;
  const std::size_t n = p.size();
  if (surface_history_.size() != n) surface_history_.resize(n);
  if (neighbors_.needsRebuild(p)) rebuildNeighbors();
  for (std::size_t i = 0; i < n; ++i) {
    p.force[i] = p.mass[i] * config_.gravity_m_s2;
    p.torque[i].setZero();
  }
  const double dt = config_.time_step_s;
  pair_contacts_ = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = neighbors_.begin(i); k < neighbors_.begin(i + 1); ++k) {
      const int j = neighbors_.neighbor(k);
      const Eigen::Vector3d d = p.position[j] - p.position[i];
      const double dist2 = d.squaredNorm(), reach = p.radius[i] + p.radius[j];
      if (dist2 >= reach * reach) {
        pair_shear_[k].setZero();  // the contact opened
        continue;
      }
      const double dist = std::sqrt(dist2);
      const Eigen::Vector3d nrm = d / dist;
      const double overlap = reach - dist;
      const Eigen::Vector3d ri = (p.radius[i] - 0.5 * overlap) * nrm,
                            rj = -(p.radius[j] - 0.5 * overlap) * nrm;
      const Eigen::Vector3d v_rel = (p.velocity[j] + p.angular_velocity[j].cross(rj)) -
                                    (p.velocity[i] + p.angular_velocity[i].cross(ri));
      const double r_eff = p.radius[i] * p.radius[j] / reach;
      const double m_eff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
      const ContactForce f =
          evaluateHertzMindlin(particle_law_, r_eff, m_eff, overlap, nrm, v_rel, pair_shear_[k], dt);
      p.force[j] += f.force_on_j;
      p.force[i] -= f.force_on_j;
      p.torque[j] += rj.cross(f.force_on_j);
      p.torque[i] -= ri.cross(f.force_on_j);
      const Eigen::Vector3d mr =
          rollingResistanceTorque(particle_law_.rolling_friction, r_eff, f.normal_force_n,
                                  p.angular_velocity[i] - p.angular_velocity[j]);
      p.torque[i] += mr;
      p.torque[j] -= mr;
      ++pair_contacts_;
    }
  }
  for (auto& s : surfaces_) {
    s.force_n.setZero();
    s.torque_nm.setZero();
    s.gross_traction_n = s.resistance_n = 0.0;
    s.contacts = 0;
  }
  for (std::size_t i = 0; i < n; ++i) {
    current_.clear();
    for (int si = 0; si < int(surfaces_.size()); ++si) {
      DemSurface& s = surfaces_[si];
      hits_.clear();
      s.surface->findContacts(p.position[i], p.radius[i], hits_);
      for (const auto& h : hits_) {
        // Surface = body i (a sphere of infinite radius), particle = body j.
        const Eigen::Vector3d rj = h.point - p.position[i];
        const Eigen::Vector3d v_rel =
            p.velocity[i] + p.angular_velocity[i].cross(rj) - s.surface->velocityAt(h.point);
        Eigen::Vector3d shear = surface_history_.recall(i, si, h.point, 0.5 * p.radius[i]);
        const ContactForce f =
            evaluateHertzMindlin(s.law, p.radius[i], p.mass[i], h.overlap_m, h.normal, v_rel, shear, dt);
        current_.push_back({h.point, shear, si});
        p.force[i] += f.force_on_j;
        p.torque[i] += rj.cross(f.force_on_j);
        const Eigen::Vector3d mr = rollingResistanceTorque(s.law.rolling_friction, p.radius[i],
                                                           f.normal_force_n, -p.angular_velocity[i]);
        p.torque[i] -= mr;
        s.force_n -= f.force_on_j;
        s.torque_nm -= (h.point - s.reference_point).cross(f.force_on_j);
        if (-f.force_on_j.x() > 0.0)
          s.gross_traction_n -= f.force_on_j.x();
        else
          s.resistance_n -= f.force_on_j.x();
        ++s.contacts;
      }
    }
    surface_history_.store(i, current_);
  }
  forces_valid_ = true;
}

void DemSystem::step() {
  Particles& p = particles_;
  const double dt = config_.time_step_s;
  if (!forces_valid_) computeForces();
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.velocity[i] += 0.5 * dt / p.mass[i] * p.force[i];
    p.angular_velocity[i] += 0.5 * dt / p.inertia[i] * p.torque[i];
    p.position[i] += dt * p.velocity[i];
  }
  computeForces();
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.velocity[i] += 0.5 * dt / p.mass[i] * p.force[i];
    p.angular_velocity[i] += 0.5 * dt / p.inertia[i] * p.torque[i];
  }
  time_s_ += dt;
}

}  // namespace core
}  // namespace fedem_terramechanics
