// A rover on a terrain: its multibody dynamics from its URDF, in DART (a floating chassis, the
// URDF's joints with their damping, friction and limits, the wheels spun at commanded rates), its
// wheels the bodies of one terrain of the scene. The two are coupled at the exchange period: each
// period the terrain steps through it with the wheels moving on as they were at its start
// (core/terrain/terrain_exchange.h) and its mean wrench on each wheel is applied over DART's step of
// that period. The terrain is the scene's, in this process, or one reached through a TerrainLink
// (terrain_link.h). No ROS here: the library links the core, the loaders and DART.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "fedem_terramechanics/core/engine_build.h"
#include "fedem_terramechanics/core/rig/scene_config.h"
#include "fedem_terramechanics/core/terrain/terrain.h"
#include "fedem_terramechanics/io/urdf_wheel.h"
#include "fedem_terramechanics/vehicle/rover_config.h"
#include "fedem_terramechanics/vehicle/terrain_link.h"

namespace fedem_terramechanics {
namespace vehicle {

/// One wheel's state after a period.
struct RoverWheelState {
  core::TerrainForces forces;  ///< the terrain's mean wrench on the wheel over the period, world frame
  double spin_rad_s = 0.0;     ///< about the wheel frame's +y (the rig's sign)
  double joint_angle_rad = 0.0, joint_velocity_rad_s = 0.0;  ///< the URDF joint's own (its axis's sign)
  /// (r w - v) / max(|r w|, |v|), v the centre's speed along the wheel's heading (the rig's slip) [-]
  double slip = 0.0;
  core::WheelKinematics kinematics;  ///< the wheel frame's, at the period's end
};

class RoverSimulation {
 public:
  /// Loads the URDF (package:// through `resolve`), builds the scene's terrain carrying the wheels (each
  /// with an equal share of the rover's mass as its vertical mass) and places the rover at rest with
  /// its lowest rim `initial_clearance_m` above the ground. Throws core::ConfigError or core::Error
  /// naming what is wrong: a link that is not a wheel, a period that is not a whole number of steps or
  /// that is longer than the coupling's stability limit (unless integrator.allow_unstable_time_step).
  RoverSimulation(const core::SceneConfig& scene, const std::string& urdf_xml, const RoverConfig& config,
                  const io::PackageResolver& resolve = nullptr);
  /// The same rover on the terrain `make_link` gives for its wheels (a terrain in another process, for
  /// one), the scene supplying the guards and limits; the period past the link's stable one is refused
  /// as above.
  RoverSimulation(const core::SceneConfig& scene, const std::string& urdf_xml, const RoverConfig& config,
                  const TerrainLinkFactory& make_link, const io::PackageResolver& resolve = nullptr);
  ~RoverSimulation();

  /// Advances one exchange period. On divergence throws core::SimulationError, the rover and the
  /// terrain's exchange count kept as they were before the period.
  void step();
  /// Whole periods until the time reaches at least `time_s`.
  void advanceTo(double time_s);
  /// Wheel spin rates about each wheel frame's +y, in the order of wheel_links [rad/s].
  void setWheelSpeeds(const std::vector<double>& rad_s);
  /// A drawbar load: a horizontal force of `newtons` against the chassis's heading, applied at its
  /// centre of mass every period from now on (a towed load, a dynamometer car; 0: none). Throws
  /// core::Error for a value that is not finite.
  void setTowForce(double newtons);

  double time() const;
  double period() const;
  /// The largest period the coupling's stability estimate allows (the terrain's stable step for every
  /// wheel under its share of the weight) [s].
  double stablePeriod() const;
  std::size_t wheelCount() const;
  const std::vector<std::string>& wheelLinks() const;
  const std::vector<io::UrdfWheel>& wheels() const;
  const std::vector<RoverWheelState>& wheelStates() const;
  double mass() const;  ///< the whole rover [kg]
  Eigen::Vector3d centreOfMass() const;
  std::string rootLink() const;           ///< the URDF's root link, the chassis
  Eigen::Isometry3d chassisPose() const;  ///< the root link's frame in the world
  Eigen::Vector3d chassisLinearVelocity() const;
  Eigen::Vector3d chassisAngularVelocity() const;
  /// The terrain where it is in this process (its cloud, its counts); nullptr for a remote one.
  const core::Terrain* localTerrain() const;
  std::string terrainDescription() const;  ///< for a log line

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vehicle
}  // namespace fedem_terramechanics
