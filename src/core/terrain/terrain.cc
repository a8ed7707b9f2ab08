#include "fedem_terramechanics/core/terrain/terrain.h"

#include <algorithm>
#include <cmath>

#include "fedem_terramechanics/core/error.h"

namespace fedem_terramechanics {
namespace core {

double lowestRimZ(double radius, const WheelKinematics& wheel) {
  const double axle_z = wheel.pose.linear().col(1).normalized().z();
  return wheel.pose.translation().z() - radius * std::sqrt(std::max(0.0, 1.0 - axle_z * axle_z));
}

double wheelSinkage(double surface_z, double radius, const WheelKinematics& wheel) {
  return std::isfinite(surface_z) ? surface_z - lowestRimZ(radius, wheel) : 0.0;
}

void addMean(TerrainForces& out, const TerrainForces& sum, int steps) {
  out.force_n += sum.force_n / steps;
  out.torque_nm += sum.torque_nm / steps;
  out.gross_traction_n += sum.gross_traction_n / steps;
  out.resistance_n += sum.resistance_n / steps;
}

TerrainForces Terrain::step(const WheelKinematics& wheel, double dt_s) {
  std::vector<TerrainForces> forces;
  step(std::vector<WheelKinematics>{wheel}, dt_s, forces);
  return forces.front();
}

void Terrain::checkBodyCount(std::size_t given, const char* what) const {
  if (given != bodyCount())
    throw Error("the '" + modelName() + "' terrain carries " + std::to_string(bodyCount()) +
                " bodies; given " + std::to_string(given) + " " + what);
}

}  // namespace core
}  // namespace fedem_terramechanics
