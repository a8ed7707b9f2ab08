// The discrete-element system: sand spheres, their contacts with each other and with FE surfaces,
// integrated with velocity Verlet (translation and rotation) under gravity.
//
// First cut of the DEM engine (issue 3): serial, particles kept in insertion order. Pair contact
// history (the Mindlin spring) is stored beside the neighbour list and carried over when the list is
// rebuilt; surface contact history is kept per particle and matched by contact point.
#pragma once

#include <memory>
#include <vector>

#include "fedem_terramechanics/core/hertz_mindlin.h"
#include "fedem_terramechanics/core/mesh_surface.h"
#include "fedem_terramechanics/core/neighbor_list.h"
#include "fedem_terramechanics/core/particles.h"
#include "fedem_terramechanics/core/surface_history.h"

namespace fedem_terramechanics {
namespace core {

struct DemConfig {
  Material particle_material;          ///< the sand (seed Table 1: 75 GPa, 0.3, 2400)
  ContactPairParams particle_contact;  ///< sand-sand
  Eigen::Vector3d gravity_m_s2{0.0, 0.0, -9.81};
  double time_step_s = 1e-6;
  double skin_m = 1e-3;  ///< neighbour-list skin [m]
};

/// A surface in the DEM and what it has received from the particles this step (world frame).
struct DemSurface {
  std::shared_ptr<MeshSurface> surface;
  ContactLaw law;                                             ///< particle-surface law
  Eigen::Vector3d reference_point = Eigen::Vector3d::Zero();  ///< torque reference [m]
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();          ///< force of the particles on it [N]
  Eigen::Vector3d torque_nm = Eigen::Vector3d::Zero();        ///< about reference_point [N m]
  double gross_traction_n = 0.0, resistance_n = 0.0;          ///< sums of +/- F_x of its contacts
  int contacts = 0;
};

class DemSystem {
 public:
  explicit DemSystem(const DemConfig& config);

  Particles& particles() { return particles_; }
  const Particles& particles() const { return particles_; }
  /// Adds a surface of `material` touching the sand with `contact`; returns its index.
  int addSurface(std::shared_ptr<MeshSurface> surface, const Material& material,
                 const ContactPairParams& contact,
                 const Eigen::Vector3d& reference_point = Eigen::Vector3d::Zero());
  DemSurface& surface(int i) { return surfaces_[i]; }

  /// One velocity-Verlet step.
  void step();
  double time() const { return time_s_; }
  const NeighborList& neighbors() const { return neighbors_; }
  /// Pair contacts with positive overlap after the last force evaluation.
  int pairContacts() const { return pair_contacts_; }

 private:
  void computeForces();
  void rebuildNeighbors();

  DemConfig config_;
  ContactLaw particle_law_;
  Particles particles_;
  NeighborList neighbors_;
  std::vector<Eigen::Vector3d> pair_shear_;  // aligned with the neighbour list
  std::vector<DemSurface> surfaces_;
  SurfaceHistory surface_history_;
  std::vector<SurfaceHit> hits_;
  std::vector<SurfaceContactState> current_;
  double time_s_ = 0.0;
  bool forces_valid_ = false;
  int pair_contacts_ = 0;
};

}  // namespace core
}  // namespace fedem_terramechanics
