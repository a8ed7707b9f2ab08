// The co-simulation terrain node: the terrain for a vehicle that lives in another simulator.
//
// Each BodyStates on body_states (the bodies' poses and twists at an exchange's start, stamped with
// the terrain's time) advances the terrain one exchange period (cosim.exchange_period_s) with the
// bodies moving on as given, and is answered on body_wrenches with each body's mean wrench over the
// period, its sinkage and contacts (core/terrain/terrain_exchange.h). The exchange last answered,
// sent again, is answered again. A refused exchange is answered with the reason and steps nothing; a
// terrain that stops (a guard) answers why, writes its last good state to cosim.state_file and exits
// 2. Every name is relative to the node's namespace or private.
// Parameters: robot_description (searched upwards), the scene and `cosim` under ~ (docs/cosim.md).
// Publishes: body_wrenches, terrain_cloud (when subscribed), /diagnostics. Services: ~height
// (TerrainHeight). Written: ~loaded/exchange_period_s, ~loaded/time_step_s, ~loaded/body_links,
// ~loaded/terrain_model, ~loaded/vertical_masses_kg, ~loaded/coupling_period_limit_s (the coupling's
// stability estimate for these bodies), ~loaded/body_radii_m, ~loaded/body_widths_m (each wheel's as
// loaded: a mesh's largest radius; written last).
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "fedem_terramechanics/BodyStates.h"
#include "fedem_terramechanics/BodyWrenches.h"
#include "fedem_terramechanics/TerrainHeight.h"
#include "fedem_terramechanics/core/engine_build.h"
#include "fedem_terramechanics/core/terrain/terrain_exchange.h"
#include "fedem_terramechanics/ros/terrain_node_config.h"
#include "fedem_terramechanics/ros/wall_throttle.h"

namespace fedem_terramechanics {

class TerrainNode {
 public:
  /// Loads and validates everything; throws core::Error (the caller exits 1 with its message).
  TerrainNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  /// Runs until shutdown, cosim.end_time_s (0), a stop (2) or a partner silent past cosim.timeout_s (3).
  int run();

 private:
  void onBodies(const fedem_terramechanics::BodyStates::ConstPtr& msg);
  bool onHeight(TerrainHeight::Request& req, TerrainHeight::Response& res);
  void answer(const ros::Time& stamp, const std::string& error,
              const std::vector<core::TerrainForces>& forces);
  void publishCloud();
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);
  void saveLastGoodState();
  std::string fingerprint() const;
  bool partnerGone() const;

  ros::NodeHandle nh_, pnh_;
  TerrainNodeConfig cosim_;
  core::SceneConfig scene_;
  std::vector<std::string> names_;
  std::vector<Eigen::Matrix3d> wheel_in_link_;  // each body's wheel frame in its link frame
  std::unique_ptr<core::TerrainExchange> exchange_;
  std::string stopped_;  // why the terrain stopped, once it has
  long refused_ = 0;
  double next_cloud_s_ = 0.0;
  ros::WallTime last_exchange_wall_;
  WallThrottle refuse_throttle_{1.0};  // (wall time: the terrain's time stands still while refusing)
  std::vector<core::TerrainForces> last_;
  fedem_terramechanics::BodyWrenches last_answer_;  // the last exchange answered (names empty: none)
  ros::Publisher answer_pub_, cloud_pub_;
  ros::Subscriber bodies_sub_;
  ros::ServiceServer height_srv_;
  diagnostic_updater::Updater diagnostics_;
};

}  // namespace fedem_terramechanics
