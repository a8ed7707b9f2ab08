#include "fedem_terramechanics/core/terrain/terrain_factory.h"

#include <cmath>
#include <sstream>
#include <string>

#include "fedem_terramechanics/core/terrain/dem_terrain.h"
#include "fedem_terramechanics/core/terrain/rigid_terrain.h"
#include "fedem_terramechanics/core/terrain/wong_reece_terrain.h"

namespace fedem_terramechanics {
namespace core {

namespace {
using Bodies = std::vector<TerrainBody>;
using Maker = std::unique_ptr<Terrain> (*)(const SceneConfig&, const Bodies&);

std::unique_ptr<Terrain> makeRigid(const SceneConfig& s, const Bodies& b) {
  return std::make_unique<RigidTerrain>(s.terrain.rigid, b, s.wheel);
}

std::unique_ptr<Terrain> makeDem(const SceneConfig& s, const Bodies& b) {
  return std::make_unique<DemTerrain>(s.terrain.dem, s.terrain.rigid, b, s.wheel);
}

std::unique_ptr<Terrain> makeWongReece(const SceneConfig& s, const Bodies& b) {
  return std::make_unique<WongReeceTerrain>(s.terrain.wong_reece, s.terrain.rigid, b, s.wheel);
}

struct Entry {
  const char* name;
  Maker make;
};
// The one registration table of terrain models.
const Entry kTerrains[] = {{"rigid", &makeRigid}, {"dem", &makeDem}, {"wong_reece", &makeWongReece}};
}  // namespace

std::vector<std::string> terrainModelNames() {
  std::vector<std::string> names;
  for (const auto& e : kTerrains) names.push_back(e.name);
  return names;
}

std::string terrainModelList() {
  std::string names;
  for (const auto& n : terrainModelNames()) names += (names.empty() ? "" : ", ") + n;
  return names;
}

double resolvedProbeRadius(const SceneConfig& scene, const WheelGeometry& wheel, double load_n) {
  if (scene.wheel.mesh_probe_radius_m > 0.0 || !wheel.from_mesh) return scene.wheel.mesh_probe_radius_m;
  const ContactLaw law =
      ContactLaw::make(scene.wheel.material, scene.terrain.rigid.material, scene.wheel.terrain_contact);
  return meshProbeRadius(wheel, load_n, law.e_star_pa, scene.wheel.mesh_probe_overlap_fraction);
}

double resolvedProbeRadius(const SceneConfig& scene, const WheelGeometry& wheel) {
  return resolvedProbeRadius(scene, wheel, scene.rig.vertical_load_n);
}

double checkedStableTimeStep(const Terrain& terrain, const SceneConfig& scene,
                             const std::vector<double>& loads_n) {
  const double stable = terrain.stableTimeStep(loads_n) * scene.integrator.max_step_fraction;
  const double dt = scene.integrator.time_step_s;
  if (dt > stable && !scene.integrator.allow_unstable_time_step) {
    std::ostringstream s;
    s << "integrator.time_step_s = " << dt << " exceeds the stability limit of the '" << terrain.modelName()
      << "' terrain: largest allowed step " << stable
      << " s (integrator.max_step_fraction = " << scene.integrator.max_step_fraction
      << "); set integrator.allow_unstable_time_step: true to run past it anyway";
    throw ConfigError({s.str()});
  }
  return stable;
}

double couplingPeriodLimit(const Terrain& terrain, const SceneConfig& scene,
                           const std::vector<double>& loads_n) {
  return terrain.couplingTimeStep(loads_n) * scene.integrator.max_step_fraction;
}

std::unique_ptr<Terrain> makeTerrain(const SceneConfig& scene, const std::vector<TerrainBody>& bodies) {
  if (bodies.empty()) throw Error("makeTerrain: a terrain carries at least one body");
  for (const TerrainBody& b : bodies) {
    b.wheel.validate();
    if (!(b.vertical_mass_kg > 0.0) || !std::isfinite(b.vertical_mass_kg))
      throw Error("makeTerrain: wheel '" + b.wheel.link_name + "' has a vertical mass of " +
                  std::to_string(b.vertical_mass_kg) + " kg (must be positive and finite)");
  }
  for (const auto& e : kTerrains)
    if (scene.terrain.model == e.name) return e.make(scene, bodies);
  throw Error("terrain.model = '" + scene.terrain.model +
              "' is not a terrain model (valid: " + terrainModelList() + ")");
}

std::unique_ptr<Terrain> makeTerrain(const SceneConfig& given, const WheelGeometry& wheel,
                                     double vertical_mass_kg) {
  SceneConfig scene = given;
  scene.wheel.mesh_probe_radius_m = resolvedProbeRadius(given, wheel);
  return makeTerrain(scene, std::vector<TerrainBody>{{wheel, vertical_mass_kg, 0.0}});
}

}  // namespace core
}  // namespace fedem_terramechanics
