#include "fedem_terramechanics/ros/terrain_node.h"

#include <ros/callback_queue.h>
#include <sensor_msgs/PointCloud2.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "fedem_terramechanics/core/dem/dem_system.h"
#include "fedem_terramechanics/core/terrain/terrain_factory.h"
#include "fedem_terramechanics/io/data_paths.h"
#include "fedem_terramechanics/io/scene_yaml.h"
#include "fedem_terramechanics/io/urdf_wheel.h"
#include "fedem_terramechanics/ros/body_conversions.h"
#include "fedem_terramechanics/ros/conversions.h"
#include "fedem_terramechanics/ros/node_support.h"

namespace fedem_terramechanics {
namespace {

// The bodies of cosim.body_links, each from its link in the URDF and its joint; the wheel frame's axes
// in the link's into `wheel_in_link`.
std::vector<core::TerrainBody> loadBodies(const std::string& urdf, const TerrainNodeConfig& cosim,
                                          const core::SceneConfig& scene,
                                          std::vector<Eigen::Matrix3d>& wheel_in_link) {
  std::vector<core::TerrainBody> bodies;
  for (std::size_t k = 0; k < cosim.body_links.size(); ++k) {
    io::UrdfWheelOptions opt;
    opt.wheel_link = cosim.body_links[k];
    opt.wheel_joint = "";  // the joint the link hangs from
    const io::UrdfWheel wheel = io::wheelFromUrdf(urdf, opt, packageResolver());
    const double mass = cosim.verticalMass(k);
    bodies.push_back(
        {wheel.geometry, mass, core::resolvedProbeRadius(scene, wheel.geometry, mass * core::kGravity_m_s2)});
    wheel_in_link.push_back(wheel.wheelFrameInLink());
  }
  return bodies;
}

}  // namespace

TerrainNode::TerrainNode(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), diagnostics_(nh, pnh) {
  TerrainNodeScene loaded =
      terrainNodeSceneFromYaml(privateParameters(pnh_), "parameters " + pnh_.getNamespace());
  cosim_ = loaded.cosim;
  scene_ = loaded.scene;
  core::DemSystem::setThreads(cosim_.threads);
  io::resolveDataPaths(scene_, packageResolver());
  const std::vector<core::TerrainBody> bodies =
      loadBodies(loadRobotDescription(pnh_), cosim_, scene_, wheel_in_link_);
  names_ = cosim_.body_links;
  std::unique_ptr<core::Terrain> terrain = core::makeTerrain(scene_, bodies);
  const std::vector<double> loads = core::bodyWeights(bodies);
  core::checkedStableTimeStep(*terrain, scene_, loads);
  const double coupling_limit = core::couplingPeriodLimit(*terrain, scene_, loads);
  exchange_ = std::make_unique<core::TerrainExchange>(
      std::move(terrain), scene_.integrator.time_step_s, cosim_.exchange_period_s,
      scene_.guards.max_overlap_fraction, scene_.guards.max_speed_m_s);
  ROS_INFO(
      "fedem_terrain: terrain '%s' (%zu particles) carrying %zu bodies; each exchange %g s = %d steps of "
      "%g s; engine %s on %d thread(s)",
      exchange_->terrain().modelName().c_str(), exchange_->terrain().particleCount(), bodies.size(),
      exchange_->period(), exchange_->stepsPerExchange(), scene_.integrator.time_step_s, core::enginePath(),
      core::DemSystem::threads());
  for (const std::string& w : exchange_->terrain().setUpWarnings()) ROS_WARN("fedem_terrain: %s", w.c_str());
  pnh_.setParam("loaded/exchange_period_s", exchange_->period());
  pnh_.setParam("loaded/time_step_s", scene_.integrator.time_step_s);
  pnh_.setParam("loaded/body_links", names_);
  pnh_.setParam("loaded/terrain_model", exchange_->terrain().modelName());
  std::vector<double> radii, widths, masses;
  for (const core::TerrainBody& b : bodies) {
    radii.push_back(b.wheel.radius_m);
    widths.push_back(b.wheel.width_m);
    masses.push_back(b.vertical_mass_kg);
  }
  pnh_.setParam("loaded/vertical_masses_kg", masses);
  // The coupling's stability estimate for these bodies (a partner refuses a longer period of its own).
  pnh_.setParam("loaded/coupling_period_limit_s", coupling_limit);
  pnh_.setParam("loaded/body_radii_m", radii);
  pnh_.setParam("loaded/body_widths_m", widths);  // (the last written: a partner waits for it)
  answer_pub_ = nh_.advertise<fedem_terramechanics::BodyWrenches>("body_wrenches", 100);
  cloud_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("terrain_cloud", 2);
  diagnostics_.setHardwareID(exchange_->terrain().modelName() + " terrain");
  diagnostics_.add("terrain", this, &TerrainNode::diagnose);
  // Every exchange is kept (none dropped): the partner waits for each answer.
  bodies_sub_ = nh_.subscribe("body_states", 100, &TerrainNode::onBodies, this);
  height_srv_ = pnh_.advertiseService("height", &TerrainNode::onHeight, this);
}

void TerrainNode::answer(const ros::Time& stamp, const std::string& error,
                         const std::vector<core::TerrainForces>& forces) {
  fedem_terramechanics::BodyWrenches m = ros_conv::toBodyWrenchesMsg(forces, names_);
  m.header.stamp = stamp;
  m.header.frame_id = cosim_.world_frame;
  m.error = error;
  answer_pub_.publish(m);
  if (error.empty()) last_answer_ = m;
}

void TerrainNode::onBodies(const fedem_terramechanics::BodyStates::ConstPtr& msg) {
  last_exchange_wall_ = ros::WallTime::now();
  // The exchange last answered, sent again (a partner that missed the answer, or sent before this
  // node's subscription was up): answered again, nothing stepped.
  if (!last_answer_.names.empty() && std::abs((msg->header.stamp - last_answer_.header.stamp).toNSec()) <= 1)
    return answer_pub_.publish(last_answer_);
  if (!stopped_.empty()) return answer(msg->header.stamp, "the terrain has stopped: " + stopped_, {});
  const double t = exchange_->time();
  const ros::Time expected = ros_conv::toRosTime(t);
  std::vector<core::WheelKinematics> bodies;
  std::string refused;
  // (Within a nanosecond: a partner may round the period's multiples its own way.)
  if (std::abs((msg->header.stamp - expected).toNSec()) > 1) {
    std::ostringstream s;
    s.precision(9);
    s << "an exchange stamped t = " << std::fixed << msg->header.stamp.toSec()
      << " s; the terrain is at t = " << t << " s (exchanges come in order, one period of "
      << exchange_->period() << " s apart)";
    refused = s.str();
  } else {
    try {
      bodies = ros_conv::fromBodyStatesMsg(*msg, names_, wheel_in_link_);
    } catch (const core::Error& e) {
      refused = e.what();
    }
  }
  if (!refused.empty()) {
    ++refused_;
    if (refuse_throttle_.due())
      ROS_ERROR("fedem_terrain: exchange refused, nothing stepped: %s", refused.c_str());
    return answer(msg->header.stamp, refused, {});
  }
  try {
    last_ = exchange_->exchange(t, bodies);
  } catch (const core::SimulationError& e) {
    stopped_ = e.what();
    ROS_ERROR("fedem_terrain: the terrain stopped, %s; its last good state (t = %.6f s) is kept", e.what(),
              t);
    return answer(msg->header.stamp, stopped_, {});
  }
  answer(msg->header.stamp, "", last_);
  if (exchange_->time() + 0.5 * scene_.integrator.time_step_s >= next_cloud_s_) {
    publishCloud();
    next_cloud_s_ = (std::floor(exchange_->time() * cosim_.cloud_rate_hz) + 1.0) / cosim_.cloud_rate_hz;
  }
}

bool TerrainNode::onHeight(TerrainHeight::Request& req, TerrainHeight::Response& res) {
  const core::Terrain& terrain = exchange_->terrain();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(req.x) || !std::isfinite(req.y) || !(req.half_x >= 0.0) || !(req.half_y >= 0.0)) {
    res.surface_z = res.highest_z = nan;
    return true;
  }
  res.surface_z = terrain.surfaceHeight(req.x, req.y);
  res.highest_z = terrain.highestPointUnder(req.x, req.y, req.half_x, req.half_y);  // (the surface at least)
  res.soft = terrain.softGroundAt(req.x, req.y);
  return true;
}

void TerrainNode::publishCloud() {
  if (cloud_pub_.getNumSubscribers() == 0) return;
  cloud_pub_.publish(ros_conv::terrainCloud(exchange_->terrain(), cosim_.world_frame, cosim_.cloud_stride,
                                            exchange_->time()));
}

void TerrainNode::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  if (!stopped_.empty())
    status.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "stopped: " + stopped_);
  else
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "exchanging");
  const core::Terrain& terrain = exchange_->terrain();
  status.add("time_s", exchange_->time());
  status.add("exchange_period_s", exchange_->period());
  status.add("bodies", names_.size());
  status.add("refused_exchanges", refused_);
  status.add("particles", terrain.particleCount());
  status.add("moving_particles", terrain.movingParticles());
  status.add("removed_particles", terrain.removedParticles());
  for (std::size_t k = 0; k < last_.size() && k < names_.size(); ++k)
    status.add(names_[k] + " contacts", last_[k].contacts);
}

std::string TerrainNode::fingerprint() const {
  YAML::Emitter e;
  e << io::sceneToYaml(scene_);
  std::ostringstream s;
  s.precision(17);
  s << e.c_str() << "\nexchange " << exchange_->period() << "\nbodies";
  for (const std::string& n : names_) s << " " << n;
  return s.str();
}

void TerrainNode::saveLastGoodState() {
  try {
    const std::string path = io::dataPathForWriting(cosim_.state_file, packageResolver());
    core::ByteWriter w;
    w.str(fingerprint());
    exchange_->saveState(w);
    core::writeStateFile(path, w.bytes());
    ROS_ERROR("fedem_terrain: last good state saved to %s", path.c_str());
  } catch (const core::Error& e) {
    ROS_ERROR("fedem_terrain: could not save the last good state: %s", e.what());
  }
}

bool TerrainNode::partnerGone() const {
  if (!(cosim_.timeout_s > 0.0)) return false;
  const double silent = (ros::WallTime::now() - last_exchange_wall_).toSec();
  if (silent < cosim_.timeout_s) return false;
  ROS_ERROR("fedem_terrain: no exchange on %s for %.1f s (cosim.timeout_s); the run ends at t = %.6f s",
            nh_.resolveName("body_states").c_str(), silent, exchange_->time());
  return true;
}

int TerrainNode::run() {
  last_exchange_wall_ = ros::WallTime::now();
  ros::WallTime last_diag;
  while (ros::ok()) {
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
    if ((ros::WallTime::now() - last_diag).toSec() >= 1.0 / cosim_.diagnostics_rate_hz) {
      diagnostics_.force_update();
      last_diag = ros::WallTime::now();
    }
    if (!stopped_.empty()) {
      saveLastGoodState();
      diagnostics_.force_update();
      ros::WallDuration(0.2).sleep();  // (the answer that says why reaches the partner first)
      return 2;
    }
    if (cosim_.end_time_s > 0.0 &&
        exchange_->time() + 0.5 * scene_.integrator.time_step_s >= cosim_.end_time_s) {
      ROS_INFO("fedem_terrain: reached cosim.end_time_s = %g s", cosim_.end_time_s);
      ros::WallDuration(0.2).sleep();
      return 0;
    }
    if (partnerGone()) return 3;
  }
  return 0;
}

}  // namespace fedem_terramechanics
