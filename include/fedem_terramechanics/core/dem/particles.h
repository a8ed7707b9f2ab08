// Sand particles: polydisperse spheres stored field by field (structure of arrays), one owner.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace fedem_terramechanics {
namespace core {

struct Particles {
  std::vector<Eigen::Vector3d> position;          ///< [m]
  std::vector<Eigen::Vector3d> velocity;          ///< [m/s]
  std::vector<Eigen::Vector3d> angular_velocity;  ///< [rad/s]
  std::vector<Eigen::Vector3d> force;             ///< accumulated this step [N]
  std::vector<Eigen::Vector3d> torque;            ///< accumulated this step [N m]
  std::vector<double> radius;                     ///< [m]
  std::vector<double> mass;                       ///< [kg]
  std::vector<double> inertia;                    ///< solid sphere 2/5 m r^2 [kg m^2]
  std::vector<std::uint32_t> id;                  ///< stable identity (survives reordering)

  std::size_t size() const { return position.size(); }
  /// Appends a sphere of the given radius and density at rest.
  void add(const Eigen::Vector3d& p, double radius_m, double density_kg_m3);
  double kineticEnergy() const;
  /// Reorders every array: the particle at new index k is the one at old index order[k].
  /// New particle k is old particle order[k]; particles the order leaves out are dropped.
  void permute(const std::vector<int>& order);
  /// Memory held per particle by these arrays [bytes].
  static constexpr std::size_t bytesPerParticle() {
    return 5 * sizeof(Eigen::Vector3d) + 3 * sizeof(double) + 4;
  }
};

}  // namespace core
}  // namespace fedem_terramechanics
