// The Wong-Reece terrain: the semi-empirical rigid-wheel model over a soil region, after the hard
// strip (terrain.rigid, cut where the soil begins). Each step the stresses are integrated at each
// wheel's current sinkage and slip, in the plane of the wheel (its forward direction, axle x up, and
// the vertical); the vehicle's vertical motion finds the sinkage where W(z) = load (the soil's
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
  WongReeceTerrain(const WongReeceConfig& config, const RigidTerrainConfig& strip,
                   const std::vector<TerrainBody>& bodies, const WheelContactConfig& wheel_contact);

  std::string modelName() const override { return "wong_reece"; }
  std::size_t bodyCount() const override { return bodies_.size(); }
  using Terrain::step;
  void step(const std::vector<WheelKinematics>& bodies, double dt_s,
            std::vector<TerrainForces>& forces) override;
  double surfaceHeight(double x_m, double y_m) const override;
  bool softGroundAt(double x_m, double y_m) const override { return overSoil(x_m, y_m); }
  double stableTimeStep(const std::vector<double>& vertical_loads_n) const override;
  /// The rut field: over each square cell of rut_cell_m, the lowest rim height a wheel passed it at
  /// (the undisturbed surface where none has).
  void samplePoints(std::vector<TerrainPoint>& out) const override;
  void reset() override;
  void saveState(ByteWriter& w) const override;
  void restoreState(ByteReader& r) override;

  const WongReeceSoil& soil() const { return soil_; }
  /// Forces of body k's soil contact at the last step (zero when it was off the soil).
  const WongReeceForces& lastSoilForces(std::size_t k = 0) const { return last_[k]; }

 private:
  bool overSoil(double x, double y) const;
  // Body k's soil contact at `wheel`, added to `out`.
  void soilContact(std::size_t k, const WheelKinematics& wheel, TerrainForces& out);
  // The rut cells under the wheel's width across its axle, lowered to `lowest`.
  void cutRut(const Eigen::Vector3d& centre, const Eigen::Vector3d& axle, double width_m, double lowest);
  double stableTimeStep(const TerrainBody& body, double load_n) const;

  WongReeceConfig config_;
  WongReeceSoil soil_;
  std::vector<TerrainBody> bodies_;
  std::unique_ptr<RigidTerrain> strip_;  // null when the strip lies wholly inside the soil
  int rut_nx_ = 1, rut_ny_ = 1;          // the rut field's cells along x and across y
  std::vector<double> rut_z_;            // cell (ix, iy) at ix * rut_ny_ + iy
  std::vector<WongReeceForces> last_;    // per body
};

}  // namespace core
}  // namespace fedem_terramechanics
