// Core types <-> ROS messages. The only place where the two meet; each has a round-trip test.
#pragma once

#include <geometry_msgs/WrenchStamped.h>
#include <ros/time.h>
#include <sensor_msgs/PointCloud2.h>

#include <cmath>
#include <string>
#include <vector>

#include "fedem_terramechanics/WheelCommand.h"
#include "fedem_terramechanics/WheelState.h"
#include "fedem_terramechanics/core/rig/wheel_simulation.h"
#include "fedem_terramechanics/core/terrain/terrain.h"

namespace fedem_terramechanics {
namespace ros_conv {

/// Simulated seconds -> ros::Time (exact to the nanosecond).
ros::Time toRosTime(double time_s);

fedem_terramechanics::WheelState toWheelStateMsg(const core::WheelReport& report,
                                                 const std::string& terrain_model, std::int64_t step,
                                                 const std::string& frame_id);
core::WheelReport fromWheelStateMsg(const fedem_terramechanics::WheelState& msg);

/// The terrain wrench on the wheel, expressed in `frame_id` (the wheel link) whose orientation in the
/// world is `world_from_link`; reference point: the wheel centre (the link origin).
geometry_msgs::WrenchStamped toWrenchMsg(const core::WheelReport& report,
                                         const Eigen::Matrix3d& world_from_link, const std::string& frame_id);

core::RigCommand fromCommandMsg(const fedem_terramechanics::WheelCommand& msg);

/// Fields x, y, z, radius, vx, vy, vz (float32), one point per terrain point, in `frame_id`.
/// `stride` keeps every stride-th point (decimation); points outside [lo, hi] are dropped.
sensor_msgs::PointCloud2 toPointCloud(const std::vector<core::TerrainPoint>& points,
                                      const std::string& frame_id, int stride, const Eigen::Vector3f& lo,
                                      const Eigen::Vector3f& hi);
std::vector<core::TerrainPoint> fromPointCloud(const sensor_msgs::PointCloud2& cloud);
/// The terrain's points (Terrain::samplePoints) as such a cloud, stamped with the simulated time.
sensor_msgs::PointCloud2 terrainCloud(const core::Terrain& terrain, const std::string& frame_id, int stride,
                                      double time_s,
                                      const Eigen::Vector3f& lo = Eigen::Vector3f::Constant(-INFINITY),
                                      const Eigen::Vector3f& hi = Eigen::Vector3f::Constant(INFINITY));

}  // namespace ros_conv
}  // namespace fedem_terramechanics
