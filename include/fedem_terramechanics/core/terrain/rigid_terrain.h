// Hard terrain: a rigid triangulated strip, touched by the wheel's contact probes through the same
// Hertz-Mindlin sphere-surface law the DEM uses against surfaces.
#pragma once

#include <vector>

#include "fedem_terramechanics/core/contact/hertz_mindlin.h"
#include "fedem_terramechanics/core/dem/surface_history.h"
#include "fedem_terramechanics/core/geometry/mesh_surface.h"
#include "fedem_terramechanics/core/rig/scene_config.h"
#include "fedem_terramechanics/core/rig/wheel.h"
#include "fedem_terramechanics/core/terrain/terrain.h"
#include "fedem_terramechanics/core/terrain/terrain_body.h"

namespace fedem_terramechanics {
namespace core {

class RigidTerrain : public Terrain {
 public:
  /// Each body's probes (makeWheelProbes) share its vertical mass among the contacts of a step: the
  /// effective mass m* of each is the body's vertical mass over its contacts then.
  RigidTerrain(const RigidTerrainConfig& config, const std::vector<TerrainBody>& bodies,
               const WheelContactConfig& contact);

  std::string modelName() const override { return "rigid"; }
  std::size_t bodyCount() const override { return bodies_.size(); }
  using Terrain::step;
  void step(const std::vector<WheelKinematics>& bodies, double dt_s,
            std::vector<TerrainForces>& forces) override;
  double surfaceHeight(double x_m, double y_m) const override;
  double stableTimeStep(const std::vector<double>& vertical_loads_n) const override;
  void reset() override;
  void saveState(ByteWriter& w) const override;
  void restoreState(ByteReader& r) override;
  void samplePoints(std::vector<TerrainPoint>& out) const override;

  const MeshSurface& surface() const { return surface_; }
  const RigidTerrainConfig& config() const { return config_; }
  /// Body k's probes.
  const std::vector<ContactProbe>& probes(std::size_t k = 0) const { return bodies_[k].probes; }

 private:
  struct Body {
    std::vector<ContactProbe> probes;
    double vertical_mass_kg, radius_m;
    SurfaceHistory history;  // a probe's contacts with the strip
  };
  TerrainForces stepBody(Body& body, const WheelKinematics& wheel, double dt);
  double stableTimeStep(const Body& body, double load_n) const;

  RigidTerrainConfig config_;
  MeshSurface surface_;
  ContactLaw law_;
  std::vector<Body> bodies_;
  std::vector<SurfaceHit> hits_;
};

}  // namespace core
}  // namespace fedem_terramechanics
