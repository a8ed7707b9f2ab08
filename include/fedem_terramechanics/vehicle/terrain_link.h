// How a rover reaches its terrain: once per coupling period an exchange (the wheels' poses and twists
// at its start in, the terrain's mean wrench on each over the period out), and where the ground is,
// to set the rover down. The terrain is in this process (makeLocalTerrainLink: the scene's terrain
// through core::TerrainExchange) or in another (the ROS layer's RemoteTerrainLink: a terrain_node
// across the co-simulation interface, docs/cosim.md); the rover is the same either way.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fedem_terramechanics/core/rig/scene_config.h"
#include "fedem_terramechanics/core/terrain/terrain.h"
#include "fedem_terramechanics/core/terrain/terrain_body.h"

namespace fedem_terramechanics {
namespace vehicle {

/// One wheel as the terrain carries it: its URDF link, its body (geometry, vertical mass, probe
/// radius) and its wheel frame's axes in the link's frame.
struct LinkedWheel {
  std::string link;
  core::TerrainBody body;
  Eigen::Matrix3d wheel_in_link = Eigen::Matrix3d::Identity();
};

class TerrainLink {
 public:
  virtual ~TerrainLink() = default;
  /// The exchange that starts at time(), the wheels' kinematics (wheel frames, world) in the order the
  /// link was made with; afterwards time() is a period later. Throws core::SimulationError when the
  /// terrain stops or does not answer, core::Error when it refuses the wheels' motion (not finite,
  /// faster than its guard): time() is then unchanged.
  virtual const std::vector<core::TerrainForces>& exchange(
      const std::vector<core::WheelKinematics>& wheels) = 0;
  virtual double time() const = 0;
  virtual double period() const = 0;
  /// The top of the ground under the footprint of half-extents (half_x, half_y) at (x, y); not finite
  /// where there is no terrain [m].
  virtual double highestPointUnder(double x, double y, double half_x, double half_y) const = 0;
  /// The longest coupling period the terrain's stability estimate allows its wheels [s].
  virtual double stablePeriod() const = 0;
  /// What the terrain is, for a log line ("terrain 'dem' (34312 particles)").
  virtual std::string description() const = 0;
  /// The terrain itself where it is in this process (its cloud, its counts); nullptr otherwise.
  virtual const core::Terrain* localTerrain() const { return nullptr; }
};

/// Makes the link for the rover's wheels at the requested period (0: the terrain's own step).
using TerrainLinkFactory =
    std::function<std::unique_ptr<TerrainLink>(const std::vector<LinkedWheel>& wheels, double period_s)>;

/// The scene's terrain in this process carrying the wheels, stepped at integrator.time_step_s with the
/// scene's guards. Throws core::ConfigError for a terrain step past the terrain's stable step (unless
/// integrator.allow_unstable_time_step) or a period that is not a whole number of steps.
std::unique_ptr<TerrainLink> makeLocalTerrainLink(const core::SceneConfig& scene,
                                                  const std::vector<LinkedWheel>& wheels, double period_s);

}  // namespace vehicle
}  // namespace fedem_terramechanics
