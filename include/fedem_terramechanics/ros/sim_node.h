// The simulator node: a thin adapter. init -> load and validate -> build the core -> loop.
//
// Every name is relative to the node's namespace or private (docs/node.md), so that several
// simulators run side by side in their own namespaces; the ROS-wide topics are tf and /diagnostics.
// Parameters: robot_description (searched upwards), the scene under ~ (node, rig, terrain, wheel,
// integrator, guards: docs/configuration.md; unknown keys are errors). Written: ~loaded/*.
// Subscribes: cmd (WheelCommand), cmd_angular_velocity, cmd_linear_velocity (std_msgs/Float64).
// Publishes: clock, wheel_state, wheel_wrench, terrain_cloud, joint_states, tf, /diagnostics.
// Services: ~reset, ~pause, ~unpause (std_srvs/Empty), ~save_state (SaveState).
// Checkpoints: the whole simulation every node.checkpoint_period_s of wall time; node.resume restarts
// from the last one.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>
#include <std_msgs/Float64.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/transform_broadcaster.h>

#include <memory>
#include <string>

#include "fedem_terramechanics/SaveState.h"
#include "fedem_terramechanics/WheelCommand.h"
#include "fedem_terramechanics/core/rig/checkpoint.h"
#include "fedem_terramechanics/core/rig/run_profile.h"
#include "fedem_terramechanics/core/rig/wheel_simulation.h"
#include "fedem_terramechanics/io/urdf_wheel.h"
#include "fedem_terramechanics/ros/node_config.h"
#include "fedem_terramechanics/ros/wall_throttle.h"

namespace fedem_terramechanics {

class SimNode {
 public:
  /// Loads and validates everything; throws core::Error (the caller exits non-zero with its message).
  SimNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  /// Runs until shutdown or node.end_time_s; returns the process exit code.
  int run();

 private:
  void onAngular(const std_msgs::Float64::ConstPtr& msg);
  void onLinear(const std_msgs::Float64::ConstPtr& msg);
  void onCommand(const fedem_terramechanics::WheelCommand::ConstPtr& msg);
  bool applyCommand(const core::RigCommand& c, const char* source);
  /// Float64 commands do not advance a lock-step run: refused there, with what to send instead.
  bool refusedInLockStep(const char* topic);
  void checkStamp(const ros::Time& stamp);
  bool onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  bool onPause(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  bool onUnpause(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  bool onSaveState(SaveState::Request& req, SaveState::Response& res);

  void advance(double until_s, bool publish);
  void publishState();
  void publishWheelState();  // wheel_state alone (what a lock-step controller answers)
  void publishCloud();
  void publishDiagnostics(bool force);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);
  void publishClock();
  void warnWhileWaiting();
  // Lock-step: the controller has been silent past node.lock_step_timeout_s (said once, as an error).
  bool controllerGone() const;
  // Once a second of wall time: does the ROS master answer, and is it the one this node registered
  // with (its pid)? Says when it goes and when it (or a new one) comes back.
  void watchMaster();
  // Once a second of wall time: ~node/threads, applied when it changed (node.threads).
  void watchThreads();
  std::string fingerprint() const;
  // Checkpoints (node.checkpoint_period_s): the file named by node.checkpoint_file or made from the
  // node's name; restored at start with node.resume.
  std::string checkpointPath() const;
  void resumeFromCheckpoint();
  void checkpoint(bool now);
  // The last checkpoint at a clean exit, and what the checkpoints cost.
  void finishCheckpoints();
  // Where the run's wall time went (node.profile_file): logged, and written when a file is named.
  void reportCost();
  // At every exit: the last checkpoint (unless diverged) and the cost.
  void finish();
  std::string frame(const std::string& name) const { return node_.frame_prefix + name; }

  ros::NodeHandle nh_, pnh_;
  io::UrdfWheel urdf_;
  NodeConfig node_;  // the node's own settings (the scene's `node` section)
  std::unique_ptr<core::WheelSimulation> sim_;
  core::RigCommand command_;
  bool paused_ = false;
  int pending_periods_ = 0;        // lock-step
  ros::WallTime last_state_wall_;  // when wheel_state was last published (the lock-step repeat)
  ros::WallTime waiting_since_;    // lock-step: since when no command has come
  bool waiting_ = false;
  std::string error_;  // set when the run diverged
  long rejected_commands_ = 0;
  std::size_t reported_removed_ = 0;  // removed particles already logged
  double next_publish_s_ = 0.0, next_cloud_s_ = 0.0;
  ros::WallTime last_diag_wall_;
  std::int64_t last_diag_step_ = 0;
  double last_diag_sim_s_ = 0.0;
  double steps_per_second_ = 0.0, real_time_factor_ = 0.0;
  ros::WallTime rtf_wall_start_;  // reference of the real-time-factor cap
  double rtf_sim_start_ = 0.0;
  std::unique_ptr<core::Checkpointer> checkpoint_;
  ros::WallTime run_wall_start_;
  core::RunProfile profile_;
  double waited_s_ = 0.0;  // lock-step: wall time spent waiting for commands
  bool resumed_ = false;
  int master_pid_ = 0;  // of the master this node registered with
  bool master_lost_ = false;
  ros::WallTime master_checked_;
  ros::WallTime threads_checked_;
  int threads_ = 0;  // node.threads as last applied
  // The repeated messages, each at most once per its period of wall time.
  WallThrottle reject_throttle_{1.0}, float_throttle_{5.0}, stamp_throttle_{5.0}, waiting_throttle_{5.0},
      checkpoint_throttle_{60.0}, threads_throttle_{60.0};

  ros::Publisher clock_pub_, state_pub_, wrench_pub_, cloud_pub_, joint_pub_;
  ros::Subscriber ang_sub_, lin_sub_, cmd_sub_;
  ros::ServiceServer reset_srv_, pause_srv_, unpause_srv_, save_srv_;
  tf2_ros::TransformBroadcaster tf_;
  diagnostic_updater::Updater diagnostics_;
};

}  // namespace fedem_terramechanics
