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

namespace fedem_terramechanics {
namespace core {

class RigidTerrain : public Terrain {
 public:
  /// @param probe_mass_kg  effective mass m* of each probe contact (the wheel's vertical mass / probes)
  RigidTerrain(const RigidTerrainConfig& config, const WheelGeometry& wheel,
               const WheelContactConfig& contact, double probe_mass_kg);

  std::string modelName() const override { return "rigid"; }
  TerrainForces step(const WheelKinematics& wheel, double dt_s) override;
  double surfaceHeight(double x_m, double y_m) const override;
  double stableTimeStep(double vertical_load_n, double vertical_mass_kg) const override;
  void reset() override;
  void saveState(ByteWriter& w) const override;
  void restoreState(ByteReader& r) override;
  void samplePoints(std::vector<TerrainPoint>& out) const override;

  const MeshSurface& surface() const { return surface_; }
  const RigidTerrainConfig& config() const { return config_; }
  const std::vector<ContactProbe>& probes() const { return probes_; }

 private:
  RigidTerrainConfig config_;
  MeshSurface surface_;
  std::vector<ContactProbe> probes_;
  ContactLaw law_;
  double probe_mass_kg_;
  SurfaceHistory history_;
  std::vector<SurfaceHit> hits_;
};

}  // namespace core
}  // namespace fedem_terramechanics
