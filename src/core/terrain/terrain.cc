#include "fedem_terramechanics/core/terrain/terrain.h"

#include "fedem_terramechanics/core/error.h"

namespace fedem_terramechanics {
namespace core {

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
