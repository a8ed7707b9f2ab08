// A rover's terrain in a terrain_node (docs/cosim.md), reached across the co-simulation interface:
// each exchange is published on the terrain node's body_states and its answer awaited on its
// body_wrenches, on a callback queue of this link's own (the rover node's other callbacks do not run
// in the middle of a step); where the ground is comes from its ~height service. The exchange not
// answered within a second is sent again (the node answers a repeated exchange again).
#pragma once

#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "fedem_terramechanics/BodyWrenches.h"
#include "fedem_terramechanics/core/engine_build.h"
#include "fedem_terramechanics/vehicle/terrain_link.h"

namespace fedem_terramechanics {

class RemoteTerrainLink : public vehicle::TerrainLink {
 public:
  /// `node`: the terrain node's full name (/namespace/name; its topics are in its namespace). Waits
  /// up to `timeout_s` of wall time for it to have loaded its terrain and for its topics to connect.
  /// Throws core::ConfigError naming what does not fit: no such node in time, bodies other than the
  /// wheels' links in their order, radii or widths other than the wheels', vertical masses other than
  /// the wheels' shares (they set the contacts' damping), a period other than `period_s` (where > 0).
  RemoteTerrainLink(const std::string& node, const std::vector<vehicle::LinkedWheel>& wheels, double period_s,
                    double timeout_s);

  /// Throws core::SimulationError for an answer that carries an error (the terrain refused the
  /// exchange or has stopped), no answer within the timeout, or a shutdown while waiting.
  const std::vector<core::TerrainForces>& exchange(const std::vector<core::WheelKinematics>& wheels) override;
  double time() const override { return double(exchanges_) * period_s_; }
  double period() const override { return period_s_; }
  /// From the node's ~height; throws core::Error when the service does not answer.
  double highestPointUnder(double x, double y, double half_x, double half_y) const override;
  double stablePeriod() const override { return stable_period_s_; }
  std::string description() const override;

 private:
  void waitForNode(double timeout_s);
  void checkFits(const std::vector<vehicle::LinkedWheel>& wheels, double period_s) const;
  void onAnswer(const fedem_terramechanics::BodyWrenches::ConstPtr& msg);

  std::string node_;
  ros::CallbackQueue queue_;  // (before the subscriber, which it outlives)
  ros::NodeHandle nh_;        // the terrain node's namespace, on queue_
  ros::Publisher states_pub_;
  ros::Subscriber answers_sub_;
  std::vector<std::string> names_;
  std::vector<Eigen::Matrix3d> wheel_in_link_;
  std::string model_;
  double period_s_ = 0.0, stable_period_s_ = 0.0, timeout_s_ = 0.0;
  long exchanges_ = 0;
  ros::Time awaited_;
  bool answered_ = false;
  fedem_terramechanics::BodyWrenches answer_;
  std::vector<core::TerrainForces> forces_;
};

}  // namespace fedem_terramechanics
