#include "fedem_terramechanics/ros/rover_node.h"

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/PointCloud2.h>

#include <cmath>
#include <limits>

#include "fedem_terramechanics/RoverState.h"
#include "fedem_terramechanics/core/dem/dem_system.h"
#include "fedem_terramechanics/core/rig/wheel.h"
#include "fedem_terramechanics/io/scene_yaml.h"
#include "fedem_terramechanics/ros/body_conversions.h"
#include "fedem_terramechanics/ros/conversions.h"
#include "fedem_terramechanics/ros/node_support.h"
#include "fedem_terramechanics/ros/remote_terrain_link.h"

namespace fedem_terramechanics {
namespace {

// Lock-step: how long the node waits for a command before it publishes its last state again [s, wall].
constexpr double kLockStepRepeatS = 0.5;

}  // namespace

RoverNode::RoverNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh), diagnostics_(nh, pnh) {
  RoverNodeScene loaded =
      roverNodeSceneFromYaml(privateParameters(pnh_), "parameters " + pnh_.getNamespace());
  node_ = loaded.node;
  core::DemSystem::setThreads(node_.threads);
  io::resolveDataPaths(loaded.scene, packageResolver());
  const std::string urdf = loadRobotDescription(pnh_);
  if (node_.terrain_node.empty()) {
    sim_ = std::make_unique<vehicle::RoverSimulation>(loaded.scene, urdf, loaded.rover, packageResolver());
  } else {
    const RoverNodeConfig& c = node_;
    sim_ = std::make_unique<vehicle::RoverSimulation>(
        loaded.scene, urdf, loaded.rover,
        [&c](const std::vector<vehicle::LinkedWheel>& wheels, double period_s) {
          return std::make_unique<RemoteTerrainLink>(c.terrain_node, wheels, period_s, c.terrain_timeout_s);
        },
        packageResolver());
  }
  drive_ = vehicle::skidSteerOf(*sim_);
  base_link_ = sim_->rootLink();
  for (const io::UrdfWheel& w : sim_->wheels()) joint_names_.push_back(w.joint_name);
  ROS_INFO(
      "fedem_rover: rover '%s' of %.2f kg on %zu wheels (track %.3f m, radius %.3f m); %s; "
      "coupled every %g s (stable estimate %g s); engine %s on %d thread(s)",
      base_link_.c_str(), sim_->mass(), sim_->wheelCount(), drive_.track_m, drive_.radius_m,
      sim_->terrainDescription().c_str(), sim_->period(), sim_->stablePeriod(), core::enginePath(),
      core::DemSystem::threads());
  pnh_.setParam("loaded/wheel_links", sim_->wheelLinks());
  pnh_.setParam("loaded/track_m", drive_.track_m);
  pnh_.setParam("loaded/wheel_radius_m", drive_.radius_m);
  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("clock", 10);
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 100);
  joint_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_states", 100);
  state_pub_ = nh_.advertise<fedem_terramechanics::RoverState>("rover_state", 100);
  cloud_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("terrain_cloud", 2);
  diagnostics_.setHardwareID(sim_->terrainDescription());
  diagnostics_.add("rover", this, &RoverNode::diagnose);
  twist_sub_ = nh_.subscribe("cmd_vel", 10, &RoverNode::onTwist, this);
  cmd_sub_ = nh_.subscribe("cmd", 100, &RoverNode::onCommand, this);
}

bool RoverNode::apply(const std::vector<double>& speeds, const char* source) {
  try {
    sim_->setWheelSpeeds(speeds);
    last_command_s_ = sim_->time();
    return true;
  } catch (const core::Error& e) {
    ++rejected_commands_;
    if (reject_throttle_.due()) ROS_WARN("fedem_rover: rejected %s: %s; holding the last", source, e.what());
    return false;
  }
}

void RoverNode::onTwist(const geometry_msgs::Twist::ConstPtr& msg) {
  if (node_.lock_step) {
    ++rejected_commands_;
    if (reject_throttle_.due())
      ROS_WARN(
          "fedem_rover: lock-step: a Twist on %s does not advance the simulation; send "
          "fedem_terramechanics/RoverCommand on %s",
          twist_sub_.getTopic().c_str(), cmd_sub_.getTopic().c_str());
    return;
  }
  apply(drive_.wheelSpeeds(msg->linear.x, msg->angular.z), "cmd_vel");
}

void RoverNode::onCommand(const fedem_terramechanics::RoverCommand::ConstPtr& msg) {
  apply(msg->wheel_speeds.empty() ? drive_.wheelSpeeds(msg->twist.linear.x, msg->twist.angular.z)
                                  : msg->wheel_speeds,
        "cmd");
  if (node_.lock_step) ++pending_periods_;
}

void RoverNode::publishState() {
  const ros::Time stamp = ros_conv::toRosTime(sim_->time());
  rosgraph_msgs::Clock clock;
  clock.clock = stamp;
  clock_pub_.publish(clock);
  const Eigen::Isometry3d pose = sim_->chassisPose();
  nav_msgs::Odometry odom;  // the chassis in the odom frame, its twist in its own frame (nav_msgs)
  odom.header.stamp = stamp;
  odom.header.frame_id = frame(node_.odom_frame);
  odom.child_frame_id = frame(base_link_);
  odom.pose.pose.position.x = pose.translation().x();
  odom.pose.pose.position.y = pose.translation().y();
  odom.pose.pose.position.z = pose.translation().z();
  odom.pose.pose.orientation = ros_conv::toQuaternionMsg(pose.linear());
  odom.twist.twist.linear = ros_conv::toVector3Msg(pose.linear().transpose() * sim_->chassisLinearVelocity());
  odom.twist.twist.angular =
      ros_conv::toVector3Msg(pose.linear().transpose() * sim_->chassisAngularVelocity());
  odom_pub_.publish(odom);
  geometry_msgs::TransformStamped t;
  t.header = odom.header;
  t.child_frame_id = odom.child_frame_id;
  t.transform.translation = ros_conv::toVector3Msg(pose.translation());
  t.transform.rotation = odom.pose.pose.orientation;
  tf_.sendTransform(t);
  sensor_msgs::JointState js;
  fedem_terramechanics::RoverState st;
  js.header.stamp = st.header.stamp = stamp;
  st.header.frame_id = frame(node_.odom_frame);
  js.name = joint_names_;
  st.wheels = sim_->wheelLinks();
  for (const vehicle::RoverWheelState& w : sim_->wheelStates()) {
    js.position.push_back(w.joint_angle_rad);
    js.velocity.push_back(w.joint_velocity_rad_s);
    st.spin.push_back(w.spin_rad_s);
    st.slip.push_back(w.slip);
    st.sinkage.push_back(w.forces.sinkage_m);
    st.gross_traction.push_back(w.forces.gross_traction_n);
    st.resistance.push_back(w.forces.resistance_n);
    st.contact_count.push_back(std::uint32_t(std::max(0, w.forces.contacts)));
    geometry_msgs::Wrench wrench;
    wrench.force = ros_conv::toVector3Msg(w.forces.force_n);
    wrench.torque = ros_conv::toVector3Msg(w.forces.torque_nm);
    st.wrenches.push_back(wrench);
    const Eigen::Matrix3d to_hub = core::hubFrame(w.kinematics.pose.linear()).transpose();
    wrench.force = ros_conv::toVector3Msg(to_hub * w.forces.force_n);
    wrench.torque = ros_conv::toVector3Msg(to_hub * w.forces.torque_nm);
    st.hub_wrenches.push_back(wrench);
  }
  joint_pub_.publish(js);
  state_pub_.publish(st);
  last_state_wall_ = ros::WallTime::now();
}

void RoverNode::publishCloud() {
  // (A remote terrain publishes its own cloud, in its terrain node's namespace.)
  if (cloud_pub_.getNumSubscribers() == 0 || !sim_->localTerrain()) return;
  cloud_pub_.publish(ros_conv::terrainCloud(*sim_->localTerrain(), frame(node_.odom_frame),
                                            node_.cloud_stride, sim_->time()));
}

void RoverNode::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  if (!error_.empty())
    status.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "stopped: " + error_);
  else if (rejected_commands_ > 0)
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "commands rejected");
  else
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "running");
  status.add("time_s", sim_->time());
  status.add("rejected_commands", rejected_commands_);
  status.add("terrain", sim_->terrainDescription());
  if (const core::Terrain* terrain = sim_->localTerrain()) {
    status.add("particles", terrain->particleCount());
    status.add("moving_particles", terrain->movingParticles());
    status.add("removed_particles", terrain->removedParticles());
  }
}

void RoverNode::advance(double until_s, bool publish) {
  while (sim_->time() + 0.5 * sim_->period() < until_s && error_.empty()) {
    if (!node_.lock_step && node_.command_timeout_s > 0.0 &&
        sim_->time() - last_command_s_ > node_.command_timeout_s)
      sim_->setWheelSpeeds(std::vector<double>(sim_->wheelCount(), 0.0));
    try {
      sim_->step();
    } catch (const core::SimulationError& e) {
      error_ = e.what();
      ROS_ERROR("fedem_rover: run stopped, %s; the last good state (t = %.6f s) is kept", e.what(),
                sim_->time());
      return;
    }
    if (publish && sim_->time() + 0.5 * sim_->period() >= next_publish_s_) {
      publishState();
      next_publish_s_ += 1.0 / node_.publish_rate_hz;
    }
    if (sim_->time() + 0.5 * sim_->period() >= next_cloud_s_) {
      publishCloud();
      next_cloud_s_ += 1.0 / node_.cloud_rate_hz;
    }
  }
}

bool RoverNode::controllerGone() const {
  if (!node_.lock_step || !(node_.lock_step_timeout_s > 0.0)) return false;
  const double silent = (ros::WallTime::now() - waiting_since_).toSec();
  if (silent < node_.lock_step_timeout_s) return false;
  ROS_ERROR(
      "fedem_rover: lock-step: no RoverCommand on %s for %.1f s (rover_node.lock_step_timeout_s); the run "
      "ends at t = %.6f s",
      cmd_sub_.getTopic().c_str(), silent, sim_->time());
  return true;
}

int RoverNode::run() {
  publishState();
  next_publish_s_ = 1.0 / node_.publish_rate_hz;
  const ros::WallTime wall0 = ros::WallTime::now();
  ros::WallTime last_diag;
  waiting_since_ = wall0;
  const double chunk = std::max(sim_->period(), 1.0 / node_.publish_rate_hz);
  while (ros::ok()) {
    ros::spinOnce();
    if ((ros::WallTime::now() - last_diag).toSec() >= 1.0 / node_.diagnostics_rate_hz) {
      diagnostics_.force_update();
      last_diag = ros::WallTime::now();
    }
    if (!error_.empty()) {
      diagnostics_.force_update();
      return 2;
    }
    if (node_.end_time_s > 0.0 && sim_->time() + 0.5 * sim_->period() >= node_.end_time_s) {
      ROS_INFO("fedem_rover: reached end_time_s = %g s", node_.end_time_s);
      return 0;
    }
    if (node_.lock_step && pending_periods_ == 0) {
      if ((ros::WallTime::now() - last_state_wall_).toSec() >= kLockStepRepeatS) publishState();
      if (controllerGone()) return 3;
      ros::WallDuration(0.0005).sleep();
      continue;
    }
    if (node_.lock_step) {
      --pending_periods_;
      waiting_since_ = ros::WallTime::now();
      const double k = std::round(sim_->time() / node_.control_period_s) + 1.0;
      advance(k * node_.control_period_s, false);
      publishState();
      continue;
    }
    advance(sim_->time() + chunk, true);
    if (node_.real_time_factor_cap > 0.0) {
      const double ahead = sim_->time() / node_.real_time_factor_cap - (ros::WallTime::now() - wall0).toSec();
      if (ahead > 0.0) ros::WallDuration(ahead).sleep();
    }
  }
  return error_.empty() ? 0 : 2;
}

}  // namespace fedem_terramechanics
