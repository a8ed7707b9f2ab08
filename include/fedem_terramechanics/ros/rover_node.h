// The rover node: a rover from robot_description on the scene's terrain (vehicle/rover_simulation.h),
// or on a terrain node's (rover_node.terrain_node: ros/remote_terrain_link.h), driven like a ROS
// mobile base. Every name is relative to the node's namespace or private.
// Parameters: robot_description (searched upwards); the scene, `rover` and `rover_node` under ~
// (docs/rover.md). Written: ~loaded/wheel_links, ~loaded/track_m, ~loaded/wheel_radius_m.
// Subscribes: cmd_vel (geometry_msgs/Twist, through the skid-steer mixer; free-running only), cmd
// (RoverCommand: wheel speeds or a twist, stamped; in lock-step each one advances a control period).
// Publishes: clock, odom (nav_msgs/Odometry), tf odom -> base link (REP 105), joint_states,
// rover_state (RoverState: each wheel's wrench in world axes and in its hub frame, sinkage, slip),
// terrain_cloud (its own terrain only), /diagnostics.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <memory>
#include <string>
#include <vector>

#include "fedem_terramechanics/RoverCommand.h"
#include "fedem_terramechanics/core/engine_build.h"
#include "fedem_terramechanics/ros/rover_node_config.h"
#include "fedem_terramechanics/ros/wall_throttle.h"
#include "fedem_terramechanics/vehicle/rover_simulation.h"
#include "fedem_terramechanics/vehicle/skid_steer.h"

namespace fedem_terramechanics {

class RoverNode {
 public:
  /// Loads and validates everything; throws core::Error (the caller exits 1 with its message).
  RoverNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  /// Runs until shutdown or rover_node.end_time_s (0), a divergence (2), a silent lock-step controller (3).
  int run();

 private:
  void onTwist(const geometry_msgs::Twist::ConstPtr& msg);
  void onCommand(const fedem_terramechanics::RoverCommand::ConstPtr& msg);
  bool apply(const std::vector<double>& speeds, const char* source);
  void advance(double until_s, bool publish);
  void publishState();
  void publishCloud();
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);
  bool controllerGone() const;
  std::string frame(const std::string& name) const { return node_.frame_prefix + name; }

  ros::NodeHandle nh_, pnh_;
  RoverNodeConfig node_;
  std::unique_ptr<vehicle::RoverSimulation> sim_;
  vehicle::SkidSteer drive_;
  std::vector<std::string> joint_names_;
  std::string base_link_;
  std::string error_;  // why the run stopped, once it has
  int pending_periods_ = 0;
  long rejected_commands_ = 0;
  double last_command_s_ = 0.0;
  double next_publish_s_ = 0.0, next_cloud_s_ = 0.0;
  ros::WallTime waiting_since_, last_state_wall_;
  WallThrottle reject_throttle_{1.0};
  ros::Publisher clock_pub_, odom_pub_, joint_pub_, state_pub_, cloud_pub_;
  ros::Subscriber twist_sub_, cmd_sub_;
  tf2_ros::TransformBroadcaster tf_;
  diagnostic_updater::Updater diagnostics_;
};

}  // namespace fedem_terramechanics
