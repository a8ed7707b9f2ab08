#include "fedem_terramechanics/ros/sim_node.h"

#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <ros/master.h>
#include <ros/package.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/PointCloud2.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "fedem_terramechanics/WheelState.h"
#include "fedem_terramechanics/core/dem/dem_system.h"
#include "fedem_terramechanics/core/engine_build.h"
#include "fedem_terramechanics/core/rig/state_file.h"
#include "fedem_terramechanics/core/terrain/terrain_factory.h"
#include "fedem_terramechanics/io/data_paths.h"
#include "fedem_terramechanics/io/scene_yaml.h"
#include "fedem_terramechanics/ros/conversions.h"
#include "fedem_terramechanics/ros/node_support.h"

namespace fedem_terramechanics {
namespace {

// Lock-step: how long the node waits for a command before it publishes its last state again [s].
constexpr double kLockStepRepeatS = 0.5;
// Lock-step: how long the node waits for a command before it says so [s, wall].
constexpr double kLockStepSilenceS = 5.0;
// A command stamped further than this from the simulated time was likely stamped with another clock
// (wall time: a controller without use_sim_time) [s].
constexpr double kStampToleranceS = 1.0;

NodeScene loadScene(ros::NodeHandle& pnh) {
  return nodeSceneFromYaml(privateParameters(pnh), "parameters " + pnh.getNamespace());
}

}  // namespace

SimNode::SimNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh), diagnostics_(nh, pnh) {
  NodeScene loaded = loadScene(pnh_);
  node_ = loaded.node;
  threads_ = node_.threads;
  core::DemSystem::setThreads(threads_);
  core::SceneConfig& scene = loaded.scene;
  const io::PackageResolver resolve = packageResolver();
  io::resolveDataPaths(scene, resolve);
  io::UrdfWheelOptions opt;
  opt.wheel_link = node_.wheel_link;
  opt.wheel_joint = node_.wheel_joint;
  urdf_ = io::wheelFromUrdf(loadRobotDescription(pnh_), opt, resolve);
  sim_ = std::make_unique<core::WheelSimulation>(scene, urdf_.geometry);
  std::string shape = "cylinder";
  if (urdf_.geometry.from_mesh) {
    char probes[120];
    std::snprintf(probes, sizeof probes, "mesh, probe radius %.4f m%s", sim_->meshProbeRadius(),
                  scene.wheel.mesh_probe_radius_m > 0.0 ? "" : " (from the mesh)");
    shape = probes;
  }
  ROS_INFO(
      "fedem_sim: wheel '%s' r = %.4f m, b = %.4f m, %s; terrain '%s' (%zu particles); dt = %g s "
      "(stable limit %g s); engine %s on %d thread(s)",
      urdf_.geometry.link_name.c_str(), urdf_.geometry.radius_m, urdf_.geometry.width_m, shape.c_str(),
      sim_->terrain().modelName().c_str(), sim_->terrain().particleCount(), sim_->timeStep(),
      sim_->stableTimeStep(), core::enginePath(), core::DemSystem::threads());
  for (const std::string& w : sim_->terrain().setUpWarnings()) ROS_WARN("fedem_sim: %s", w.c_str());
  // The wheel's radius as loaded (for a mesh wheel, its largest distance from the axle), for
  // controllers that command v = (1 - s) r w; and the frames, for tools that look them up.
  pnh_.setParam("loaded/wheel_radius_m", urdf_.geometry.radius_m);
  pnh_.setParam("loaded/hub_frame", frame(node_.hub_frame));
  pnh_.setParam("loaded/wheel_frame", frame(urdf_.geometry.link_name));

  // The simulation's clock is relative: a launch file remaps it to /clock for the nodes on sim time,
  // or leaves it in the namespace when several simulators run at once.
  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("clock", 10);
  state_pub_ = nh_.advertise<fedem_terramechanics::WheelState>("wheel_state", 100);
  wrench_pub_ = nh_.advertise<geometry_msgs::WrenchStamped>("wheel_wrench", 100);
  cloud_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("terrain_cloud", 2);
  joint_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_states", 100);
  diagnostics_.setHardwareID(sim_->terrain().modelName() + " terrain");
  diagnostics_.add("simulation", this, &SimNode::diagnose);
  if (node_.lock_step)
    ROS_INFO(
        "fedem_sim: lock-step: each %s (fedem_terramechanics/WheelCommand) advances %g s; Float64 "
        "commands are refused in this mode",
        nh_.resolveName("cmd").c_str(), node_.control_period_s);
  ang_sub_ = nh_.subscribe("cmd_angular_velocity", 10, &SimNode::onAngular, this);
  lin_sub_ = nh_.subscribe("cmd_linear_velocity", 10, &SimNode::onLinear, this);
  cmd_sub_ = nh_.subscribe("cmd", 100, &SimNode::onCommand, this);
  reset_srv_ = pnh_.advertiseService("reset", &SimNode::onReset, this);
  pause_srv_ = pnh_.advertiseService("pause", &SimNode::onPause, this);
  unpause_srv_ = pnh_.advertiseService("unpause", &SimNode::onUnpause, this);
  save_srv_ = pnh_.advertiseService("save_state", &SimNode::onSaveState, this);
  checkpoint_ = std::make_unique<core::Checkpointer>(
      io::dataPathForWriting(checkpointPath(), packageResolver()), node_.checkpoint_period_s, fingerprint());
  if (node_.resume) resumeFromCheckpoint();
}

std::string SimNode::checkpointPath() const {
  if (!node_.checkpoint_file.empty()) return node_.checkpoint_file;
  std::string name = ros::this_node::getName();  // "/ns/fedem_sim": one file per simulator
  return "checkpoints" + name + ".bin";
}

void SimNode::resumeFromCheckpoint() {
  const std::string& path = checkpoint_->path();
  if (!checkpoint_->resume(*sim_)) {
    ROS_INFO("fedem_sim: node.resume: no checkpoint at %s; starting from the beginning", path.c_str());
    return;
  }
  resumed_ = true;
  command_ = sim_->state().command;
  ROS_INFO("fedem_sim: resumed from %s at t = %.6f s (step %ld, %s)", path.c_str(), sim_->state().time_s,
           (long)sim_->state().step, core::rigPhaseName(sim_->state().phase));
}

void SimNode::checkpoint(bool now) {
  if (!(now ? checkpoint_->write(*sim_) : checkpoint_->maybeWrite(*sim_))) {
    if (!checkpoint_->lastError().empty() && checkpoint_throttle_.due()) {
      const double last = checkpoint_->lastSimTime();
      ROS_ERROR("fedem_sim: checkpoint not written (%s); %s", checkpoint_->lastError().c_str(),
                std::isnan(last) ? "none written yet, tried again a period later"
                                 : ("the last one (t = " + std::to_string(last) + " s) stays").c_str());
    }
    return;
  }
  ROS_DEBUG("fedem_sim: checkpoint t = %.6f s to %s in %.3f s", checkpoint_->lastSimTime(),
            checkpoint_->path().c_str(), checkpoint_->lastWriteSeconds());
}

namespace {
// A line to the log, or to stdout once the node has shut down (rosconsole may be gone then).
void logLine(const char* line, bool warn = false) {
  if (ros::ok() && warn) {
    ROS_WARN("%s", line);
  } else if (ros::ok()) {
    ROS_INFO("%s", line);
  } else {
    std::printf("[ %s] %s\n", warn ? "WARN" : "INFO", line);
    std::fflush(stdout);
  }
}
}  // namespace

void SimNode::finishCheckpoints() {
  if (!(checkpoint_->period() > 0.0) || !error_.empty()) return;  // (a diverged run saves its state_file)
  checkpoint(true);
  const double wall = (ros::WallTime::now() - run_wall_start_).toSec();
  char line[400];
  std::snprintf(
      line, sizeof line,
      "fedem_sim: %zu checkpoints to %s (the last at t = %.6f s), %.3f s writing them (%.2f %% of %.1f "
      "s wall time)",
      checkpoint_->written(), checkpoint_->path().c_str(), checkpoint_->lastSimTime(),
      checkpoint_->secondsWriting(), wall > 0.0 ? 100.0 * checkpoint_->secondsWriting() / wall : 0.0, wall);
  logLine(line);
}

std::string SimNode::fingerprint() const {
  YAML::Emitter e;
  e << io::sceneToYaml(sim_->scene());
  std::ostringstream s;
  s.precision(17);
  s << e.c_str() << "\nwheel " << urdf_.geometry.radius_m << " " << urdf_.geometry.width_m << " "
    << urdf_.geometry.mass_kg << " " << urdf_.geometry.mesh.size();
  return s.str();
}

bool SimNode::applyCommand(const core::RigCommand& c, const char* source) {
  try {
    sim_->setCommand(c);
    command_ = c;
    return true;
  } catch (const core::Error& e) {
    ++rejected_commands_;
    if (reject_throttle_.due())
      ROS_WARN("fedem_sim: rejected %s: %s; holding the last good command (w = %g rad/s, v = %g m/s)", source,
               e.what(), command_.angular_velocity_rad_s, command_.linear_velocity_m_s);
    return false;
  }
}

bool SimNode::refusedInLockStep(const char* topic) {
  if (!node_.lock_step) return false;
  ++rejected_commands_;
  if (float_throttle_.due())
    ROS_ERROR(
        "fedem_sim: refused a Float64 on %s: in lock-step (node.lock_step) only a "
        "fedem_terramechanics/WheelCommand on %s advances the simulation; send that, or run "
        "with node.lock_step false",
        nh_.resolveName(topic).c_str(), nh_.resolveName("cmd").c_str());
  return true;
}

void SimNode::checkStamp(const ros::Time& stamp) {
  if (stamp.isZero()) return;  // unstamped
  const double off = stamp.toSec() - sim_->state().time_s;
  if (std::abs(off) > kStampToleranceS)
    if (stamp_throttle_.due())
      ROS_WARN(
          "fedem_sim: a command stamped %.3f s %s the simulated time (t = %.3f s) is applied on "
          "arrival all the same; is the controller on /use_sim_time?",
          std::abs(off), off > 0 ? "after" : "before", sim_->state().time_s);
}

void SimNode::onAngular(const std_msgs::Float64::ConstPtr& msg) {
  if (refusedInLockStep("cmd_angular_velocity")) return;
  core::RigCommand c = command_;
  c.angular_velocity_rad_s = msg->data;
  applyCommand(c, "cmd_angular_velocity");
}

void SimNode::onLinear(const std_msgs::Float64::ConstPtr& msg) {
  if (refusedInLockStep("cmd_linear_velocity")) return;
  core::RigCommand c = command_;
  c.linear_velocity_m_s = msg->data;
  applyCommand(c, "cmd_linear_velocity");
}

void SimNode::onCommand(const fedem_terramechanics::WheelCommand::ConstPtr& msg) {
  checkStamp(msg->header.stamp);
  applyCommand(ros_conv::fromCommandMsg(*msg), "cmd");
  // In lock-step every command, accepted or not, advances one period: the controller is never stalled.
  if (node_.lock_step) ++pending_periods_;
  waiting_ = false;
}

bool SimNode::onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  sim_->reset();
  command_ = core::RigCommand{};
  error_.clear();
  next_publish_s_ = next_cloud_s_ = 0.0;
  pending_periods_ = 0;
  rtf_wall_start_ = ros::WallTime::now();  // the real-time cap counts from here again
  rtf_sim_start_ = sim_->state().time_s;
  ROS_INFO("fedem_sim: reset");
  return true;
}

bool SimNode::onPause(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  paused_ = true;
  return true;
}

bool SimNode::onUnpause(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  paused_ = false;
  return true;
}

bool SimNode::onSaveState(SaveState::Request& req, SaveState::Response& res) {
  try {
    const std::string path =
        io::dataPathForWriting(req.path.empty() ? node_.state_file : req.path, packageResolver());
    core::saveSimulationState(path, *sim_, fingerprint());
    res.success = true;
    res.message = "saved t = " + std::to_string(sim_->state().time_s) + " s to " + path;
  } catch (const core::Error& e) {
    res.success = false;
    res.message = e.what();
  }
  return true;
}

void SimNode::publishClock() {
  rosgraph_msgs::Clock c;
  c.clock = ros_conv::toRosTime(sim_->state().time_s);
  clock_pub_.publish(c);
}

void SimNode::publishWheelState() {
  last_state_wall_ = ros::WallTime::now();
  state_pub_.publish(ros_conv::toWheelStateMsg(sim_->report(), sim_->terrain().modelName(),
                                               sim_->state().step, node_.world_frame));
}

void SimNode::publishState() {
  const core::WheelReport& r = sim_->report();
  const ros::Time stamp = ros_conv::toRosTime(r.time_s);
  const std::string link = frame(urdf_.geometry.link_name), carriage_frame = frame(urdf_.parent_link);
  const std::string hub = frame(node_.hub_frame);
  publishWheelState();
  // Wheel link orientation in the world: the joint origin turned by the joint angle about its axis.
  const double joint_angle = urdf_.geometry.joint_axis_sign * sim_->state().spin_angle_rad;
  const Eigen::Quaterniond joint_rot(urdf_.joint_origin.linear());
  const Eigen::Quaterniond link_rot =
      joint_rot * Eigen::Quaterniond(Eigen::AngleAxisd(joint_angle, urdf_.joint_axis));
  // The hub's axes are the world's (the carriage does not turn): in it, force.x is the drawbar pull
  // and force.z the vertical reaction.
  if (node_.wrench_frame == "wheel")
    wrench_pub_.publish(ros_conv::toWrenchMsg(r, link_rot.toRotationMatrix(), link));
  else
    wrench_pub_.publish(ros_conv::toWrenchMsg(r, Eigen::Matrix3d::Identity(), hub));

  sensor_msgs::JointState js;
  js.header.stamp = stamp;
  js.name.push_back(urdf_.joint_name);
  js.position.push_back(joint_angle);
  js.velocity.push_back(urdf_.geometry.joint_axis_sign * r.omega_rad_s);
  js.effort.push_back(urdf_.geometry.joint_axis_sign * r.driving_torque_nm);
  joint_pub_.publish(js);

  // world -> carriage (the wheel centre's track, minus the joint offset), carriage -> wheel, and
  // carriage -> hub (the wheel centre, not turning).
  geometry_msgs::TransformStamped carriage, wheel, hub_tf;
  carriage.header.stamp = wheel.header.stamp = hub_tf.header.stamp = stamp;
  carriage.header.frame_id = node_.world_frame;
  carriage.child_frame_id = carriage_frame;
  const Eigen::Vector3d base = r.position_m - urdf_.joint_origin.translation();
  carriage.transform.translation.x = base.x();
  carriage.transform.translation.y = base.y();
  carriage.transform.translation.z = base.z();
  carriage.transform.rotation.w = 1.0;
  wheel.header.frame_id = hub_tf.header.frame_id = carriage_frame;
  wheel.child_frame_id = link;
  hub_tf.child_frame_id = hub;
  wheel.transform.translation.x = urdf_.joint_origin.translation().x();
  wheel.transform.translation.y = urdf_.joint_origin.translation().y();
  wheel.transform.translation.z = urdf_.joint_origin.translation().z();
  wheel.transform.rotation.w = link_rot.w();
  wheel.transform.rotation.x = link_rot.x();
  wheel.transform.rotation.y = link_rot.y();
  wheel.transform.rotation.z = link_rot.z();
  hub_tf.transform.translation = wheel.transform.translation;
  hub_tf.transform.rotation.w = 1.0;
  tf_.sendTransform(std::vector<geometry_msgs::TransformStamped>{carriage, wheel, hub_tf});
}

void SimNode::finish() {
  finishCheckpoints();
  reportCost();
}

void SimNode::reportCost() {
  const double wall = (ros::WallTime::now() - run_wall_start_).toSec();
  const core::StageCost sim = profile_.total();
  const double checkpoints = checkpoint_->secondsWriting();
  const double node = std::max(0.0, wall - sim.wall_s - waited_s_ - checkpoints);
  const auto stage = [this](core::RunStage s) { return profile_.stage(s).wall_s; };
  char line[600];
  std::snprintf(
      line, sizeof line,
      "fedem_sim: %.1f s wall: the simulation %.1f s (start-up %.1f, hard ground %.1f, entering the "
      "soft ground %.1f, steady on it %.1f), waiting for lock-step commands %.1f, checkpoints %.2f, "
      "ROS and the rest %.1f; %.4g particle-steps (%.1f ns each)",
      wall, sim.wall_s, stage(core::RunStage::kStartUp), stage(core::RunStage::kHardGround),
      stage(core::RunStage::kEntering), stage(core::RunStage::kSteady), waited_s_, checkpoints, node,
      sim.terrain.particle_steps,
      sim.terrain.particle_steps > 0.0 ? 1e9 * sim.wall_s / sim.terrain.particle_steps : 0.0);
  logLine(line);
  if (node_.profile_file.empty()) return;
  try {
    const std::string path = io::dataPathForWriting(node_.profile_file, packageResolver());
    std::ofstream out(path);
    const auto wallOnly = [](double s) {
      core::StageCost c;
      c.wall_s = s;
      return c;
    };
    core::StageCost run = wallOnly(wall);
    run.sim_s = sim.sim_s;
    run.steps = sim.steps;
    profile_.writeCsv(out, {{"node_lock_step_wait", wallOnly(waited_s_)},
                            {"node_checkpoints", wallOnly(checkpoints)},
                            {"node_ros_and_rest", wallOnly(node)},
                            {"run", run}});
    out.close();
    if (!out) throw core::Error("cannot write " + path);
    std::snprintf(line, sizeof line, "fedem_sim: cost profile written to %s", path.c_str());
    logLine(line);
  } catch (const core::Error& e) {
    std::snprintf(line, sizeof line, "fedem_sim: cost profile not written: %s", e.what());
    logLine(line, true);
  }
}

void SimNode::publishCloud() {
  if (cloud_pub_.getNumSubscribers() == 0) return;
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(-INFINITY), hi = Eigen::Vector3f::Constant(INFINITY);
  const double x = sim_->state().x_m;
  if (node_.cloud_behind_m > 0.0) lo.x() = float(x - node_.cloud_behind_m);
  if (node_.cloud_ahead_m > 0.0) hi.x() = float(x + node_.cloud_ahead_m);
  cloud_pub_.publish(ros_conv::terrainCloud(sim_->terrain(), node_.world_frame, node_.cloud_stride,
                                            sim_->state().time_s, lo, hi));
}

void SimNode::publishDiagnostics(bool force) {
  const ros::WallTime now = ros::WallTime::now();
  const double wall = (now - last_diag_wall_).toSec();
  if (!force && wall < 1.0 / node_.diagnostics_rate_hz) return;
  if (wall > 0.0) {
    steps_per_second_ = double(sim_->state().step - last_diag_step_) / wall;
    real_time_factor_ = (sim_->state().time_s - last_diag_sim_s_) / wall;
  }
  last_diag_wall_ = now;
  last_diag_step_ = sim_->state().step;
  last_diag_sim_s_ = sim_->state().time_s;
  const std::size_t removed = sim_->removedParticles();
  if (removed > reported_removed_) {
    ROS_WARN(
        "fedem_sim: %zu particles removed by the guards by t = %.4f s (%zu since the last report): thrown "
        "out of the domain or pressed through a surface (terrain.dem.guards)",
        removed, sim_->state().time_s, removed - reported_removed_);
    reported_removed_ = removed;
  }
  // On the node's own wall-time rate (diagnostic_updater's period runs on ros::Time, which is the
  // simulation's here).
  diagnostics_.force_update();
}

void SimNode::diagnose(diagnostic_updater::DiagnosticStatusWrapper& st) {
  using diagnostic_msgs::DiagnosticStatus;
  if (!error_.empty())
    st.summary(DiagnosticStatus::ERROR, "diverged: " + error_);
  else if (!checkpoint_->lastError().empty())
    st.summary(DiagnosticStatus::WARN, "checkpoint not written: " + checkpoint_->lastError());
  else if (rejected_commands_ > 0)
    st.summary(DiagnosticStatus::WARN, std::to_string(rejected_commands_) + " commands rejected");
  else
    st.summary(DiagnosticStatus::OK, paused_ ? "paused" : core::rigPhaseName(sim_->state().phase));
  st.add("sim_time_s", sim_->state().time_s);
  st.add("steps_per_second", steps_per_second_);
  st.add("real_time_factor", real_time_factor_);
  st.add("kinetic_energy_j", sim_->kineticEnergy());
  st.add("phase", core::rigPhaseName(sim_->state().phase));
  st.add("rejected_commands", rejected_commands_);
  st.add("removed_particles", sim_->removedParticles());
  st.add("particles", sim_->terrain().particleCount());
  st.add("moving_particles", sim_->terrain().movingParticles());
  st.add("sleeping_particles", sim_->terrain().sleepingParticles());
  st.add("checkpoints", checkpoint_->written());
  st.add("checkpoint_failures", checkpoint_->failures());
  st.add("last_checkpoint_sim_time_s", checkpoint_->lastSimTime());
  st.add("last_checkpoint_write_s", checkpoint_->lastWriteSeconds());
}

void SimNode::warnWhileWaiting() {
  const ros::WallTime now = ros::WallTime::now();
  if (!waiting_) {
    waiting_ = true;
    waiting_since_ = now;
    return;
  }
  if ((now - waiting_since_).toSec() < kLockStepSilenceS) return;
  if (waiting_throttle_.due())
    ROS_WARN(
        "fedem_sim: lock-step: no fedem_terramechanics/WheelCommand on %s for %.0f s; the "
        "simulation waits at t = %.4f s (each command advances node.control_period_s; answer "
        "each %s)",
        nh_.resolveName("cmd").c_str(), (now - waiting_since_).toSec(), sim_->state().time_s,
        nh_.resolveName("wheel_state").c_str());
}

namespace {
// The master's pid, or 0 when it does not answer (one try, no waiting).
int masterPid() {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  if (!ros::master::execute("getPid", args, result, payload, false)) return 0;
  return payload.getType() == XmlRpc::XmlRpcValue::TypeInt ? int(payload) : 0;
}
}  // namespace

void SimNode::watchMaster() {
  const ros::WallTime now = ros::WallTime::now();
  if ((now - master_checked_).toSec() < 1.0) return;
  master_checked_ = now;
  const int pid = masterPid();
  if (master_pid_ == 0) {  // (the first answer: the master the node registered with at start)
    master_pid_ = pid;
    return;
  }
  if (pid == 0) {
    if (!master_lost_)
      ROS_WARN(
          "fedem_sim: the ROS master (%s) does not answer; the simulation goes on at t = %.3f s with the "
          "connections it has, and keeps checkpointing",
          ros::master::getURI().c_str(), sim_->state().time_s);
    master_lost_ = true;
    return;
  }
  if (master_lost_ && pid == master_pid_) ROS_INFO("fedem_sim: the ROS master answers again");
  if (pid != master_pid_) {
    std::string resume = "(no checkpoint: node.checkpoint_period_s is 0)";
    if (checkpoint_->period() > 0.0 && checkpoint_->write(*sim_))
      resume = "(t = " + std::to_string(checkpoint_->lastSimTime()) + " s, " + checkpoint_->path() + ")";
    ROS_ERROR(
        "fedem_sim: a new ROS master answers at %s (pid %d, was %d): it knows nothing of this node or its "
        "parameters, so nothing started from now on finds it. Relaunch with resume:=true (node.resume) to go "
        "on from the checkpoint just written %s",
        ros::master::getURI().c_str(), pid, master_pid_, resume.c_str());
    master_pid_ = pid;
  }
  master_lost_ = false;
}

void SimNode::watchThreads() {
  const ros::WallTime now = ros::WallTime::now();
  if ((now - threads_checked_).toSec() < 1.0) return;
  threads_checked_ = now;
  int n = threads_;
  if (!pnh_.getParamCached("node/threads", n) || n == threads_) return;
  if (n < 1 || n > 4096) {
    if (threads_throttle_.due())
      ROS_WARN("fedem_sim: node.threads %d refused (a thread count in [1, 4096]); the engine keeps %d", n,
               core::DemSystem::threads());
    return;
  }
  threads_ = n;
  core::DemSystem::setThreads(n);
  ROS_INFO("fedem_sim: the engine runs on %d threads from t = %.4f s (node.threads)", n,
           sim_->state().time_s);
}

bool SimNode::controllerGone() const {
  if (!node_.lock_step || !(node_.lock_step_timeout_s > 0.0) || !waiting_) return false;
  const double silent = (ros::WallTime::now() - waiting_since_).toSec();
  if (silent < node_.lock_step_timeout_s) return false;
  ROS_ERROR(
      "fedem_sim: lock-step: no fedem_terramechanics/WheelCommand on %s for %.1f s "
      "(node.lock_step_timeout_s); "
      "the run ends at t = %.6f s",
      nh_.resolveName("cmd").c_str(), silent, sim_->state().time_s);
  return true;
}

void SimNode::advance(double until_s, bool publish) {
  const double dt = sim_->timeStep();
  while (sim_->state().time_s + 0.5 * dt < until_s && error_.empty()) {
    try {
      profile_.step(*sim_);
    } catch (const core::SimulationError& e) {
      error_ = e.what();
      ROS_ERROR("fedem_sim: run stopped, %s; the last good state (t = %.6f s) is kept", e.what(),
                sim_->state().time_s);
      return;
    }
    if (publish && sim_->state().time_s + 0.5 * dt >= next_publish_s_) {
      publishClock();
      publishState();
      next_publish_s_ += 1.0 / node_.publish_rate_hz;
    }
    if (sim_->state().time_s + 0.5 * dt >= next_cloud_s_) {
      publishCloud();
      next_cloud_s_ += 1.0 / node_.cloud_rate_hz;
    }
  }
}

int SimNode::run() {
  last_diag_wall_ = run_wall_start_ = ros::WallTime::now();
  publishClock();
  publishState();
  // The publishing grids, continued where a resumed run left them (a fresh run's first cloud is at its
  // first step).
  const double t = sim_->state().time_s + 0.5 * sim_->timeStep();
  next_publish_s_ = (std::floor(t * node_.publish_rate_hz) + 1.0) / node_.publish_rate_hz;
  if (resumed_) next_cloud_s_ = (std::floor(t * node_.cloud_rate_hz) + 1.0) / node_.cloud_rate_hz;
  rtf_wall_start_ = ros::WallTime::now();
  rtf_sim_start_ = sim_->state().time_s;
  // Chunk of simulated time advanced between callback checks in free-running mode.
  const double chunk = std::max(sim_->timeStep(), 1.0 / node_.publish_rate_hz);
  while (ros::ok()) {
    ros::spinOnce();
    publishDiagnostics(false);
    watchMaster();
    watchThreads();
    if (!error_.empty()) {
      if (node_.exit_on_divergence) {
        try {
          const std::string path = io::dataPathForWriting(node_.state_file, packageResolver());
          core::saveSimulationState(path, *sim_, fingerprint());
          ROS_ERROR("fedem_sim: last good state saved to %s", path.c_str());
        } catch (const core::Error& e) {
          ROS_ERROR("fedem_sim: could not save the last good state: %s", e.what());
        }
        reportCost();
        publishDiagnostics(true);
        return 2;
      }
      ros::WallDuration(0.01).sleep();
      continue;
    }
    if (node_.end_time_s > 0.0 && sim_->state().time_s + 0.5 * sim_->timeStep() >= node_.end_time_s) {
      ROS_INFO("fedem_sim: reached end_time_s = %g s after %ld steps", node_.end_time_s,
               (long)sim_->state().step);
      finish();
      publishDiagnostics(true);
      return 0;
    }
    if (paused_ || (node_.lock_step && pending_periods_ == 0)) {
      // Waiting in lock-step: the last wheel_state again every half second of wall time, for a
      // controller that connected after it was published (it answers each stamp once, so this adds no
      // period). Only wheel_state: tf listeners warn about a repeated stamp.
      if (!paused_ && (ros::WallTime::now() - last_state_wall_).toSec() >= kLockStepRepeatS)
        publishWheelState();
      if (!paused_) warnWhileWaiting();
      if (!paused_ && controllerGone()) {
        finish();
        publishDiagnostics(true);
        return 3;
      }
      const ros::WallTime w0 = ros::WallTime::now();
      ros::WallDuration(0.0005).sleep();
      if (!paused_) waited_s_ += (ros::WallTime::now() - w0).toSec();
      continue;
    }
    checkpoint(false);  // (in lock-step: the period's command is in, its steps not yet taken)
    if (node_.lock_step) {
      --pending_periods_;
      // Period boundaries on an integer grid, so that rounding does not drift.
      const double k = std::round(sim_->state().time_s / node_.control_period_s) + 1.0;
      advance(k * node_.control_period_s, false);
      publishClock();
      publishState();
      continue;
    }
    advance(sim_->state().time_s + chunk, true);
    if (node_.real_time_factor_cap > 0.0) {
      const double wall_target = (sim_->state().time_s - rtf_sim_start_) / node_.real_time_factor_cap;
      const double ahead = wall_target - (ros::WallTime::now() - rtf_wall_start_).toSec();
      if (ahead > 0.0) ros::WallDuration(ahead).sleep();
    }
  }
  finish();
  return error_.empty() ? 0 : 2;
}

}  // namespace fedem_terramechanics
