// The FE-DEM terrain: a consolidated sand bed in its soil bin (DEM spheres, the bin as a finite-element
// surface), the hard-terrain strip (rigid surface), and each wheel as a moving finite-element surface,
// all in the one bed. A wheel's force is what the sand does to its mesh plus what the strip does to its
// probes. With the active region on, the sand that moves is the union of the wheels' regions.
#pragma once

#include <memory>
#include <string>

#include "fedem_terramechanics/core/bed/bed_file.h"
#include "fedem_terramechanics/core/dem/dem_system.h"
#include "fedem_terramechanics/core/terrain/dem_terrain_config.h"
#include "fedem_terramechanics/core/terrain/rigid_terrain.h"

namespace fedem_terramechanics {
namespace core {

/// The sand's surface over the x-y rectangle [lo, hi) (z ignored): the mean of the column tops over
/// square columns one diameter wide, counting the spheres whose centre lies in the rectangle [m] (NaN
/// for none). Over the whole bin it is the bed's undisturbed surface, the sinkage datum; over a
/// footprint, the surface under a bevameter's plate.
double meanColumnTop(const Particles& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

/// The bed named by `config.bed_file`, refused (ConfigError) when it is missing, empty or made for
/// another sand or bin.
DemState loadBedFor(const DemTerrainConfig& config);
/// That bed in its soil bin (the bin as the DEM's only surface, surface 0), ready to step, without the
/// run's reductions (withoutRunReductions): for experiments on the sand other than the wheel's (the
/// virtual bevameter).
std::unique_ptr<DemSystem> bedInSoilBin(const DemTerrainConfig& config);

class DemTerrain : public Terrain {
 public:
  /// Loads the bed (refused when it was made for another sand or bin). `strip` is the hard terrain.
  DemTerrain(const DemTerrainConfig& config, const RigidTerrainConfig& strip,
             const std::vector<TerrainBody>& bodies, const WheelContactConfig& wheel_contact);

  std::string modelName() const override { return "dem"; }
  std::size_t bodyCount() const override { return wheel_surfaces_.size(); }
  using Terrain::step;
  void step(const std::vector<WheelKinematics>& bodies, double dt_s,
            std::vector<TerrainForces>& forces) override;
  /// The strip's surface over the strip; over the bin, the consolidated bed's surface (the mean of its
  /// column tops at load, the sinkage datum); NaN elsewhere.
  double surfaceHeight(double x_m, double y_m) const override;
  double highestPointUnder(double x_m, double y_m, double hx_m, double hy_m) const override;
  double stableTimeStep(const std::vector<double>& vertical_loads_n) const override;
  /// The wheels' contacts with the strip: the stiffest a wheel meets (the sand's grains are the softer
  /// support); the grains' own limit bounds the terrain's step, not the coupling's.
  double couplingTimeStep(const std::vector<double>& loads_n) const override;
  double kineticEnergy() const override { return dem_.particles().kineticEnergy(); }
  std::size_t removedParticles() const override { return dem_.removedCount(); }
  std::size_t particleCount() const override { return dem_.particles().size(); }
  std::size_t movingParticles() const override { return dem_.activeCount(); }
  std::size_t sleepingParticles() const override { return dem_.sleepingCount(); }
  /// Over the bin.
  bool softGroundAt(double x_m, double y_m) const override;
  TerrainCost cost() const override;
  std::vector<std::string> setUpWarnings() const override { return dem_.setUpWarnings(); }
  void samplePoints(std::vector<TerrainPoint>& out) const override;
  void reset() override;
  void saveState(ByteWriter& w) const override;
  void restoreState(ByteReader& r) override;

  const DemSystem& dem() const { return dem_; }
  double bedSurfaceHeight() const { return bed_top_m_; }
  /// The values a bed must have been made with to be used here.
  BedDescription expectedBed() const;

 private:
  DemTerrainConfig config_;
  DemState initial_;
  double bed_top_m_ = 0.0;
  RigidTerrain strip_;  // levelled with the bed when config_.level_strip_with_bed
  DemSystem dem_;
  std::vector<int> wheel_surfaces_;  // body k's surface in dem_
  std::vector<double> wheel_radii_;  // and its wheel's radius
  // A step's sums over its substeps, per body; the region's boxes.
  std::vector<TerrainForces> sums_;
  std::vector<Eigen::AlignedBox3d> regions_;
};

}  // namespace core
}  // namespace fedem_terramechanics
