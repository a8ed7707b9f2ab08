// The co-simulation's messages <-> core types: a body's pose and twist (of its URDF link) <-> the
// kinematics of its wheel frame, the terrain's answers -> BodyWrenches. Each has a round-trip test.
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Twist.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "fedem_terramechanics/BodyStates.h"
#include "fedem_terramechanics/BodyWrenches.h"
#include "fedem_terramechanics/core/engine_build.h"
#include "fedem_terramechanics/core/terrain/terrain.h"

namespace fedem_terramechanics {
namespace ros_conv {

geometry_msgs::Vector3 toVector3Msg(const Eigen::Vector3d& v);
Eigen::Vector3d fromVector3Msg(const geometry_msgs::Vector3& v);
/// A rotation as a unit quaternion message.
geometry_msgs::Quaternion toQuaternionMsg(const Eigen::Matrix3d& rotation);

/// A link's pose and twist (world frame) as its wheel frame's kinematics: the wheel frame is the link
/// frame turned by `wheel_in_link` (the wheel frame's axes in the link's; the same origin), so the
/// twist is the link's. Throws core::Error for a value that is not finite or a quaternion whose norm is
/// not 1 within 1e-3 (it is normalised otherwise).
core::WheelKinematics fromPoseTwist(const geometry_msgs::Pose& pose, const geometry_msgs::Twist& twist,
                                    const Eigen::Matrix3d& wheel_in_link);
/// The inverse: the link's pose and twist of wheel kinematics.
void toPoseTwist(const core::WheelKinematics& wheel, const Eigen::Matrix3d& wheel_in_link,
                 geometry_msgs::Pose& pose, geometry_msgs::Twist& twist);

/// An exchange's bodies, in the order of `names` (the message's names must be those). Throws
/// core::Error naming the body and what is wrong: lists of different lengths, a name out of place, a
/// pose or twist that fromPoseTwist refuses.
std::vector<core::WheelKinematics> fromBodyStatesMsg(const fedem_terramechanics::BodyStates& msg,
                                                     const std::vector<std::string>& names,
                                                     const std::vector<Eigen::Matrix3d>& wheel_in_link);
fedem_terramechanics::BodyStates toBodyStatesMsg(const std::vector<core::WheelKinematics>& bodies,
                                                 const std::vector<std::string>& names,
                                                 const std::vector<Eigen::Matrix3d>& wheel_in_link);

/// The terrain's answers for the bodies `names` (header and error left to the caller).
fedem_terramechanics::BodyWrenches toBodyWrenchesMsg(const std::vector<core::TerrainForces>& forces,
                                                     const std::vector<std::string>& names);
/// The inverse (max_overlap_fraction is not carried); throws core::Error for lists of different lengths.
std::vector<core::TerrainForces> fromBodyWrenchesMsg(const fedem_terramechanics::BodyWrenches& msg);

}  // namespace ros_conv
}  // namespace fedem_terramechanics
