#include "fedem_terramechanics/ros/conversions.h"

#include <sensor_msgs/point_cloud2_iterator.h>

#include <cmath>

namespace fedem_terramechanics {
namespace ros_conv {

ros::Time toRosTime(double t) {
  const double sec = std::floor(t);
  std::int64_t nsec = std::llround((t - sec) * 1e9);
  std::int64_t s = static_cast<std::int64_t>(sec);
  if (nsec >= 1000000000) {
    ++s;
    nsec -= 1000000000;
  }
  return ros::Time(static_cast<std::uint32_t>(s), static_cast<std::uint32_t>(nsec));
}

fedem_terramechanics::WheelState toWheelStateMsg(const core::WheelReport& r, const std::string& terrain_model,
                                                 std::int64_t step, const std::string& frame_id) {
  fedem_terramechanics::WheelState m;
  m.header.stamp = toRosTime(r.time_s);
  m.header.frame_id = frame_id;
  m.phase = core::rigPhaseName(r.phase);
  m.terrain_model = terrain_model;
  m.slip = r.slip;
  m.angular_velocity = r.omega_rad_s;
  m.linear_velocity = r.v_m_s;
  m.drawbar_pull = r.drawbar_pull_n;
  m.gross_traction = r.gross_traction_n;
  m.resistance = r.resistance_n;
  m.normal_force = r.normal_force_n;
  m.driving_torque = r.driving_torque_nm;
  m.sinkage = r.sinkage_m;
  m.contact_count = static_cast<std::uint32_t>(r.contacts);
  m.wheel_position.x = r.position_m.x();
  m.wheel_position.y = r.position_m.y();
  m.wheel_position.z = r.position_m.z();
  m.step = static_cast<std::uint64_t>(step);
  return m;
}

core::WheelReport fromWheelStateMsg(const fedem_terramechanics::WheelState& m) {
  core::WheelReport r;
  r.time_s = m.header.stamp.toSec();
  for (auto p : {core::RigPhase::kLowering, core::RigPhase::kLoading, core::RigPhase::kDriving})
    if (m.phase == core::rigPhaseName(p)) r.phase = p;
  r.slip = m.slip;
  r.omega_rad_s = m.angular_velocity;
  r.v_m_s = m.linear_velocity;
  r.drawbar_pull_n = m.drawbar_pull;
  r.gross_traction_n = m.gross_traction;
  r.resistance_n = m.resistance;
  r.normal_force_n = m.normal_force;
  r.driving_torque_nm = m.driving_torque;
  r.sinkage_m = m.sinkage;
  r.contacts = static_cast<int>(m.contact_count);
  r.position_m = Eigen::Vector3d(m.wheel_position.x, m.wheel_position.y, m.wheel_position.z);
  return r;
}

geometry_msgs::WrenchStamped toWrenchMsg(const core::WheelReport& r, const Eigen::Matrix3d& world_from_link,
                                         const std::string& frame_id) {
  geometry_msgs::WrenchStamped m;
  m.header.stamp = toRosTime(r.time_s);
  m.header.frame_id = frame_id;
  const Eigen::Vector3d f = world_from_link.transpose() * r.force_n;
  const Eigen::Vector3d t = world_from_link.transpose() * r.torque_nm;
  m.wrench.force.x = f.x();
  m.wrench.force.y = f.y();
  m.wrench.force.z = f.z();
  m.wrench.torque.x = t.x();
  m.wrench.torque.y = t.y();
  m.wrench.torque.z = t.z();
  return m;
}

core::RigCommand fromCommandMsg(const fedem_terramechanics::WheelCommand& m) {
  core::RigCommand c;
  c.angular_velocity_rad_s = m.angular_velocity;
  c.linear_velocity_m_s = m.linear_velocity;
  return c;
}

sensor_msgs::PointCloud2 toPointCloud(const std::vector<core::TerrainPoint>& points,
                                      const std::string& frame_id, int stride, const Eigen::Vector3f& lo,
                                      const Eigen::Vector3f& hi) {
  sensor_msgs::PointCloud2 cloud;
  cloud.header.frame_id = frame_id;
  sensor_msgs::PointCloud2Modifier mod(cloud);
  mod.setPointCloud2Fields(8, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1,
                           sensor_msgs::PointField::FLOAT32, "z", 1, sensor_msgs::PointField::FLOAT32,
                           "radius", 1, sensor_msgs::PointField::FLOAT32, "vx", 1,
                           sensor_msgs::PointField::FLOAT32, "vy", 1, sensor_msgs::PointField::FLOAT32, "vz",
                           1, sensor_msgs::PointField::FLOAT32, "id", 1, sensor_msgs::PointField::UINT32);
  const std::size_t step = static_cast<std::size_t>(std::max(1, stride));
  std::vector<const core::TerrainPoint*> kept;
  for (std::size_t i = 0; i < points.size(); i += step) {
    const auto& p = points[i];
    if ((p.position_m.array() >= lo.array()).all() && (p.position_m.array() <= hi.array()).all())
      kept.push_back(&p);
  }
  mod.resize(kept.size());
  sensor_msgs::PointCloud2Iterator<float> x(cloud, "x"), rad(cloud, "radius"), vx(cloud, "vx");
  sensor_msgs::PointCloud2Iterator<std::uint32_t> id(cloud, "id");
  for (const auto* p : kept) {
    *id = p->id;
    ++id;
    x[0] = p->position_m.x();
    x[1] = p->position_m.y();
    x[2] = p->position_m.z();
    *rad = p->radius_m;
    vx[0] = p->velocity_m_s.x();
    vx[1] = p->velocity_m_s.y();
    vx[2] = p->velocity_m_s.z();
    ++x;
    ++rad;
    ++vx;
  }
  return cloud;
}

std::vector<core::TerrainPoint> fromPointCloud(const sensor_msgs::PointCloud2& cloud) {
  std::vector<core::TerrainPoint> out;
  sensor_msgs::PointCloud2ConstIterator<float> x(cloud, "x"), rad(cloud, "radius"), vx(cloud, "vx");
  sensor_msgs::PointCloud2ConstIterator<std::uint32_t> id(cloud, "id");
  for (; x != x.end(); ++x, ++rad, ++vx, ++id)
    out.push_back({Eigen::Vector3f(x[0], x[1], x[2]), *rad, Eigen::Vector3f(vx[0], vx[1], vx[2]), *id});
  return out;
}

sensor_msgs::PointCloud2 terrainCloud(const core::Terrain& terrain, const std::string& frame_id, int stride,
                                      double time_s, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  std::vector<core::TerrainPoint> points;
  terrain.samplePoints(points);
  sensor_msgs::PointCloud2 cloud = toPointCloud(points, frame_id, stride, lo, hi);
  cloud.header.stamp = toRosTime(time_s);
  return cloud;
}

}  // namespace ros_conv
}  // namespace fedem_terramechanics
