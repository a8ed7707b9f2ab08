// The Wong-Reece terrain: the semi-empirical rigid-wheel model over a soil region, after the hard
// strip (terrain.rigid, cut where the soil begins). Each step the stresses are integrated at the wheel's
// current sinkage and slip; the rig's vertical motion finds the sinkage where W(z) = load (the soil's
// reaction carries a damping term so it settles there). Outside the model's domain (sinkage beyond
// max_sinkage_fraction r, a braked or reversed wheel) it throws SimulationError: the rig keeps its last
// good state and the node reports why instead of publishing nonsense.
#pragma once

#include <memory>
#include <vector>

#include "fedem_terramechanics/core/terrain/rigid_terrain.h"
#include "fedem_terramechanics/core/terrain/wong_reece_config.h"

namespace fedem_terramechanics {
namespace core {

class WongReeceTerrain : public Terrain {
 public:
  WongReeceTerrain(const WongReeceConfig& config, const RigidTerrainConfig& strip, const WheelGeometry& wheel,
                   const WheelContactConfig& wheel_contact, double vertical_mass_kg);

  std::string modelName() const override { return "wong_reece"; }
  TerrainForces step(const WheelKinematics& wheel, double dt_s) override;
  double surfaceHeight(double x_m, double y_m) const override;
  bool softGroundAt(double x_m, double y_m) const override { return overSoil(x_m, y_m); }
  double stableTimeStep(double vertical_load_n, double vertical_mass_kg) const override;
  /// The rut (lowest rim height passed over each cell) across the wheel's width, the surface elsewhere.
  void samplePoints(std::vector<TerrainPoint>& out) const override;
  void reset() override;
  void saveState(ByteWriter& w) const override;
  void restoreState(ByteReader& r) override;

  const WongReeceSoil& soil() const { return soil_; }
  /// Forces of the last step's soil contact (zero when the wheel was off the soil).
  const WongReeceForces& lastSoilForces() const { return last_; }

 private:
  bool overSoil(double x, double y) const;

  WongReeceConfig config_;
  WongReeceSoil soil_;
  WheelGeometry wheel_;
  std::unique_ptr<RigidTerrain> strip_;  // null when the strip lies wholly inside the soil
  double vertical_mass_kg_;
  std::vector<double> rut_z_;
  WongReeceForces last_;
};

}  // namespace core
}  // namespace fedem_terramechanics
