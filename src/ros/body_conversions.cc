#include "fedem_terramechanics/ros/body_conversions.h"

#include <cmath>
#include <sstream>

#include "fedem_terramechanics/core/error.h"

namespace fedem_terramechanics {
namespace ros_conv {

geometry_msgs::Vector3 toVector3Msg(const Eigen::Vector3d& v) {
  geometry_msgs::Vector3 m;
  m.x = v.x();
  m.y = v.y();
  m.z = v.z();
  return m;
}

Eigen::Vector3d fromVector3Msg(const geometry_msgs::Vector3& v) { return {v.x, v.y, v.z}; }

geometry_msgs::Quaternion toQuaternionMsg(const Eigen::Matrix3d& rotation) {
  const Eigen::Quaterniond q(rotation);
  geometry_msgs::Quaternion m;
  m.w = q.w();
  m.x = q.x();
  m.y = q.y();
  m.z = q.z();
  return m;
}

core::WheelKinematics fromPoseTwist(const geometry_msgs::Pose& pose, const geometry_msgs::Twist& twist,
                                    const Eigen::Matrix3d& wheel_in_link) {
  const Eigen::Quaterniond q(pose.orientation.w, pose.orientation.x, pose.orientation.y, pose.orientation.z);
  core::WheelKinematics k;
  k.pose.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  k.linear_velocity = fromVector3Msg(twist.linear);
  k.angular_velocity = fromVector3Msg(twist.angular);
  if (!q.coeffs().allFinite() || !k.pose.translation().allFinite() || !k.linear_velocity.allFinite() ||
      !k.angular_velocity.allFinite())
    throw core::Error("a pose or twist that is not finite");
  if (std::abs(q.norm() - 1.0) > 1e-3) {
    std::ostringstream s;
    s << "an orientation quaternion of norm " << q.norm() << ", not 1";
    throw core::Error(s.str());
  }
  k.pose.linear() = q.normalized().toRotationMatrix() * wheel_in_link;
  return k;
}

void toPoseTwist(const core::WheelKinematics& wheel, const Eigen::Matrix3d& wheel_in_link,
                 geometry_msgs::Pose& pose, geometry_msgs::Twist& twist) {
  pose.position.x = wheel.pose.translation().x();
  pose.position.y = wheel.pose.translation().y();
  pose.position.z = wheel.pose.translation().z();
  pose.orientation = toQuaternionMsg(wheel.pose.linear() * wheel_in_link.transpose());
  twist.linear = toVector3Msg(wheel.linear_velocity);
  twist.angular = toVector3Msg(wheel.angular_velocity);
}

std::vector<core::WheelKinematics> fromBodyStatesMsg(const fedem_terramechanics::BodyStates& msg,
                                                     const std::vector<std::string>& names,
                                                     const std::vector<Eigen::Matrix3d>& wheel_in_link) {
  std::ostringstream why;
  if (msg.names.size() != names.size() || msg.poses.size() != names.size() ||
      msg.twists.size() != names.size()) {
    why << "an exchange of " << msg.names.size() << " names, " << msg.poses.size() << " poses and "
        << msg.twists.size() << " twists; the terrain carries " << names.size() << " bodies";
    throw core::Error(why.str());
  }
  std::vector<core::WheelKinematics> out;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (msg.names[k] != names[k]) {
      why << "body " << k << " of the exchange is '" << msg.names[k] << "'; the terrain's body " << k
          << " is '" << names[k] << "' (cosim.body_links, in that order)";
      throw core::Error(why.str());
    }
    try {
      out.push_back(fromPoseTwist(msg.poses[k], msg.twists[k], wheel_in_link.at(k)));
    } catch (const core::Error& e) {
      throw core::Error("body '" + names[k] + "' of the exchange has " + e.what());
    }
  }
  return out;
}

fedem_terramechanics::BodyStates toBodyStatesMsg(const std::vector<core::WheelKinematics>& bodies,
                                                 const std::vector<std::string>& names,
                                                 const std::vector<Eigen::Matrix3d>& wheel_in_link) {
  fedem_terramechanics::BodyStates m;
  m.names = names;
  m.poses.resize(bodies.size());
  m.twists.resize(bodies.size());
  for (std::size_t k = 0; k < bodies.size(); ++k)
    toPoseTwist(bodies[k], wheel_in_link.at(k), m.poses[k], m.twists[k]);
  return m;
}

fedem_terramechanics::BodyWrenches toBodyWrenchesMsg(const std::vector<core::TerrainForces>& forces,
                                                     const std::vector<std::string>& names) {
  fedem_terramechanics::BodyWrenches m;
  m.names = names;
  for (const core::TerrainForces& f : forces) {
    geometry_msgs::Wrench w;
    w.force = toVector3Msg(f.force_n);
    w.torque = toVector3Msg(f.torque_nm);
    m.wrenches.push_back(w);
    m.gross_traction.push_back(f.gross_traction_n);
    m.resistance.push_back(f.resistance_n);
    m.sinkage.push_back(f.sinkage_m);
    m.contact_count.push_back(std::uint32_t(std::max(0, f.contacts)));
  }
  return m;
}

std::vector<core::TerrainForces> fromBodyWrenchesMsg(const fedem_terramechanics::BodyWrenches& msg) {
  const std::size_t n = msg.wrenches.size();
  if (msg.gross_traction.size() != n || msg.resistance.size() != n || msg.sinkage.size() != n ||
      msg.contact_count.size() != n)
    throw core::Error("BodyWrenches: its lists are not all of one length");
  std::vector<core::TerrainForces> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    out[k].force_n = fromVector3Msg(msg.wrenches[k].force);
    out[k].torque_nm = fromVector3Msg(msg.wrenches[k].torque);
    out[k].gross_traction_n = msg.gross_traction[k];
    out[k].resistance_n = msg.resistance[k];
    out[k].sinkage_m = msg.sinkage[k];
    out[k].contacts = int(msg.contact_count[k]);
  }
  return out;
}

}  // namespace ros_conv
}  // namespace fedem_terramechanics
