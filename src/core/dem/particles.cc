#include "fedem_terramechanics/core/dem/particles.h"

#include <cmath>

namespace fedem_terramechanics {
namespace core {

void Particles::add(const Eigen::Vector3d& p, double r, double density) {
  const double m = density * 4.0 / 3.0 * M_PI * r * r * r;
  id.push_back(static_cast<std::uint32_t>(position.size()));
  position.push_back(p);
  velocity.push_back(Eigen::Vector3d::Zero());
  angular_velocity.push_back(Eigen::Vector3d::Zero());
  force.push_back(Eigen::Vector3d::Zero());
  torque.push_back(Eigen::Vector3d::Zero());
  radius.push_back(r);
  mass.push_back(m);
  inertia.push_back(0.4 * m * r * r);
}

namespace {
template <typename T>
void permuteVector(std::vector<T>& v, const std::vector<int>& order) {
  std::vector<T> out(order.size());  // a shorter order drops the particles it leaves out
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v.swap(out);
}
}  // namespace

void Particles::permute(const std::vector<int>& order) {
  permuteVector(position, order);
  permuteVector(velocity, order);
  permuteVector(angular_velocity, order);
  permuteVector(force, order);
  permuteVector(torque, order);
  permuteVector(radius, order);
  permuteVector(mass, order);
  permuteVector(inertia, order);
  permuteVector(id, order);
}

double Particles::kineticEnergy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < size(); ++i)
    e += 0.5 * mass[i] * velocity[i].squaredNorm() + 0.5 * inertia[i] * angular_velocity[i].squaredNorm();
  return e;
}

}  // namespace core
}  // namespace fedem_terramechanics
