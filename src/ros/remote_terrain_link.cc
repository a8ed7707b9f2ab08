#include "fedem_terramechanics/ros/remote_terrain_link.h"

#include <cmath>
#include <sstream>

#include "fedem_terramechanics/BodyStates.h"
#include "fedem_terramechanics/TerrainHeight.h"
#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/ros/body_conversions.h"
#include "fedem_terramechanics/ros/conversions.h"

namespace fedem_terramechanics {
namespace {

// Resends of an exchange not answered (a first message may go before the subscription is up) [s].
constexpr double kResendS = 1.0;

std::string namespaceOf(const std::string& node) {
  const std::size_t slash = node.rfind('/');
  return slash == 0 || slash == std::string::npos ? "/" : node.substr(0, slash);
}

template <class T>
T loadedParam(const std::string& node, const std::string& key) {
  T value{};
  if (!ros::param::get(node + "/loaded/" + key, value))
    throw core::ConfigError({"rover_node.terrain_node: " + node + " has no loaded/" + key +
                             " parameter (is it a fedem_terramechanics terrain_node?)"});
  return value;
}

bool near(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

}  // namespace

RemoteTerrainLink::RemoteTerrainLink(const std::string& node, const std::vector<vehicle::LinkedWheel>& wheels,
                                     double period_s, double timeout_s)
    : node_(node), nh_(namespaceOf(node)), timeout_s_(timeout_s) {
  nh_.setCallbackQueue(&queue_);
  for (const vehicle::LinkedWheel& w : wheels) {
    names_.push_back(w.link);
    wheel_in_link_.push_back(w.wheel_in_link);
  }
  states_pub_ = nh_.advertise<fedem_terramechanics::BodyStates>("body_states", 100);
  answers_sub_ = nh_.subscribe("body_wrenches", 100, &RemoteTerrainLink::onAnswer, this,
                               ros::TransportHints().tcpNoDelay());
  waitForNode(timeout_s);
  period_s_ = loadedParam<double>(node_, "exchange_period_s");
  stable_period_s_ = loadedParam<double>(node_, "coupling_period_limit_s");
  model_ = loadedParam<std::string>(node_, "terrain_model");
  checkFits(wheels, period_s);
}

void RemoteTerrainLink::waitForNode(double timeout_s) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (!ros::param::has(node_ + "/loaded/body_widths_m") || states_pub_.getNumSubscribers() == 0 ||
         answers_sub_.getNumPublishers() == 0) {
    if (!ros::ok() || ros::WallTime::now() > end) {
      std::ostringstream s;
      s << "rover_node.terrain_node: no terrain node " << node_ << " with its terrain loaded and "
        << states_pub_.getTopic() << " and " << answers_sub_.getTopic() << " connected within " << timeout_s
        << " s (rover_node.terrain_timeout_s)";
      throw core::ConfigError({s.str()});
    }
    ros::WallDuration(0.01).sleep();
  }
}

void RemoteTerrainLink::checkFits(const std::vector<vehicle::LinkedWheel>& wheels, double period_s) const {
  core::ValidationReport r;
  const std::string where = "terrain node " + node_ + ": ";
  const auto links = loadedParam<std::vector<std::string>>(node_, "body_links");
  const auto radii = loadedParam<std::vector<double>>(node_, "body_radii_m");
  const auto widths = loadedParam<std::vector<double>>(node_, "body_widths_m");
  const auto masses = loadedParam<std::vector<double>>(node_, "vertical_masses_kg");
  if (links != names_ || radii.size() != wheels.size() || widths.size() != wheels.size() ||
      masses.size() != wheels.size()) {
    std::ostringstream s;
    s << where << "carries bodies [";
    for (std::size_t k = 0; k < links.size(); ++k) s << (k ? ", " : "") << links[k];
    s << "]; the rover's wheels are [";
    for (std::size_t k = 0; k < names_.size(); ++k) s << (k ? ", " : "") << names_[k];
    s << "] (cosim.body_links, in that order)";
    throw core::ConfigError({s.str()});
  }
  for (std::size_t k = 0; k < wheels.size(); ++k) {
    const core::TerrainBody& b = wheels[k].body;
    r.require(near(radii[k], b.wheel.radius_m) && near(widths[k], b.wheel.width_m), where + names_[k],
              std::to_string(radii[k]) + " m radius, " + std::to_string(widths[k]) + " m wide",
              "the rover's wheel (" + std::to_string(b.wheel.radius_m) + " m, " +
                  std::to_string(b.wheel.width_m) + " m): the same URDF");
    r.require(near(masses[k], b.vertical_mass_kg), where + names_[k] + " vertical mass", masses[k],
              "the rover's share, " + std::to_string(b.vertical_mass_kg) + " kg (cosim.vertical_masses_kg)");
  }
  r.require(
      !(period_s > 0.0) || near(period_s_, period_s), where + "exchange period", period_s_,
      "the rover's rover.exchange_period_s, " + std::to_string(period_s) + " s (cosim.exchange_period_s)");
  r.throwIfAny();
}

void RemoteTerrainLink::onAnswer(const fedem_terramechanics::BodyWrenches::ConstPtr& msg) {
  if (std::abs((msg->header.stamp - awaited_).toNSec()) > 1) return;  // (an answer to a resend)
  answer_ = *msg;
  answered_ = true;
}

const std::vector<core::TerrainForces>& RemoteTerrainLink::exchange(
    const std::vector<core::WheelKinematics>& wheels) {
  fedem_terramechanics::BodyStates msg = ros_conv::toBodyStatesMsg(wheels, names_, wheel_in_link_);
  awaited_ = msg.header.stamp = ros_conv::toRosTime(time());
  answered_ = false;
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s_);
  ros::WallTime resend;
  std::ostringstream s;
  s.precision(9);
  s << "terrain node " << node_ << ", the exchange at t = " << std::fixed << time() << " s: ";
  while (!answered_) {
    if (!ros::ok()) throw core::SimulationError(s.str() + "shut down while waiting for the answer");
    const ros::WallTime now = ros::WallTime::now();
    if (now > end)
      throw core::SimulationError(s.str() + "no answer on " + answers_sub_.getTopic() + " within " +
                                  std::to_string(timeout_s_) + " s (rover_node.terrain_timeout_s)");
    if (now >= resend) {
      states_pub_.publish(msg);
      resend = now + ros::WallDuration(kResendS);
    }
    queue_.callAvailable(ros::WallDuration(0.01));
  }
  if (!answer_.error.empty()) throw core::SimulationError(s.str() + answer_.error);
  try {
    forces_ = ros_conv::fromBodyWrenchesMsg(answer_);
  } catch (const core::Error& e) {
    throw core::SimulationError(s.str() + "an answer that does not fit: " + e.what());
  }
  if (answer_.names != names_) throw core::SimulationError(s.str() + "an answer for other bodies");
  ++exchanges_;
  return forces_;
}

double RemoteTerrainLink::highestPointUnder(double x, double y, double half_x, double half_y) const {
  fedem_terramechanics::TerrainHeight srv;
  srv.request.x = x;
  srv.request.y = y;
  srv.request.half_x = half_x;
  srv.request.half_y = half_y;
  const std::string name = node_ + "/height";
  if (!ros::service::waitForService(name, ros::Duration(timeout_s_)) || !ros::service::call(name, srv))
    throw core::Error("terrain node " + node_ + ": its service " + name + " did not answer");
  return srv.response.highest_z;
}

std::string RemoteTerrainLink::description() const {
  return "terrain '" + model_ + "' of terrain node " + node_;
}

}  // namespace fedem_terramechanics
