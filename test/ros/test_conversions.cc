// Message conversions round-trip without a roscore.
#include <gtest/gtest.h>

#include "fedem_terramechanics/ros/conversions.h"
#include "fedem_terramechanics/ros/wall_throttle.h"
#include "fedem_terramechanics/ros/xmlrpc_yaml.h"

using namespace fedem_terramechanics;

TEST(Conversions, TimeIsExactToTheNanosecond) {
  EXPECT_EQ(ros_conv::toRosTime(1.5).sec, 1u);
  EXPECT_EQ(ros_conv::toRosTime(1.5).nsec, 500000000u);
  EXPECT_EQ(ros_conv::toRosTime(0.9999999999).sec, 1u);
  EXPECT_EQ(ros_conv::toRosTime(0.9999999999).nsec, 0u);
  EXPECT_EQ(ros_conv::toRosTime(2e-4 * 7).nsec, 1400000u);
}

TEST(Conversions, WheelStateRoundTrips) {
  core::WheelReport r;
  r.time_s = 1.25;
  r.phase = core::RigPhase::kDriving;
  r.slip = 0.3;
  r.omega_rad_s = 5;
  r.v_m_s = 0.56;
  r.drawbar_pull_n = 380;
  r.gross_traction_n = 400;
  r.resistance_n = -20;
  r.normal_force_n = 1295;
  r.driving_torque_nm = 60;
  r.sinkage_m = 0.025;
  r.contacts = 17;
  r.position_m = Eigen::Vector3d(0.4, 0, 0.14);
  const auto msg = ros_conv::toWheelStateMsg(r, "rigid", 42, "world");
  EXPECT_EQ(msg.step, 42u);
  EXPECT_EQ(msg.phase, "driving");
  const core::WheelReport b = ros_conv::fromWheelStateMsg(msg);
  EXPECT_EQ(b.time_s, r.time_s);
  EXPECT_EQ(b.phase, r.phase);
  EXPECT_EQ(b.slip, r.slip);
  EXPECT_EQ(b.drawbar_pull_n, r.drawbar_pull_n);
  EXPECT_EQ(b.resistance_n, r.resistance_n);
  EXPECT_EQ(b.normal_force_n, r.normal_force_n);
  EXPECT_EQ(b.driving_torque_nm, r.driving_torque_nm);
  EXPECT_EQ(b.sinkage_m, r.sinkage_m);
  EXPECT_EQ(b.contacts, r.contacts);
  EXPECT_EQ(b.position_m, r.position_m);
}

TEST(Conversions, WrenchIsExpressedInTheWheelLinkFrame) {
  core::WheelReport r;
  r.force_n = Eigen::Vector3d(100, 0, 1295);
  r.torque_nm = Eigen::Vector3d(0, -16, 0);
  const Eigen::Matrix3d spin = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const auto w = ros_conv::toWrenchMsg(r, spin, "wheel");
  EXPECT_EQ(w.header.frame_id, "wheel");
  const Eigen::Vector3d f(w.wrench.force.x, w.wrench.force.y, w.wrench.force.z);
  EXPECT_TRUE((spin * f).isApprox(r.force_n));
  EXPECT_NEAR(w.wrench.torque.y, -16, 1e-12);
}

TEST(Conversions, PointCloudRoundTripsWithStrideAndRegion) {
  std::vector<core::TerrainPoint> pts;
  for (int i = 0; i < 10; ++i)
    pts.push_back({Eigen::Vector3f(i * 0.1f, 0, 0), 0.005f + i * 1e-4f, Eigen::Vector3f(0, 0, -float(i)),
                   std::uint32_t(1000 + i)});
  const auto all = ros_conv::fromPointCloud(
      ros_conv::toPointCloud(pts, "world", 1, Eigen::Vector3f::Constant(-1), Eigen::Vector3f::Constant(1)));
  ASSERT_EQ(all.size(), 10u);
  EXPECT_EQ(all[7].radius_m, pts[7].radius_m);
  EXPECT_EQ(all[7].velocity_m_s, pts[7].velocity_m_s);
  EXPECT_EQ(all[7].position_m, pts[7].position_m);
  EXPECT_EQ(all[7].id, 1007u);  // a particle can be followed from cloud to cloud
  const auto some = ros_conv::fromPointCloud(
      ros_conv::toPointCloud(pts, "world", 2, Eigen::Vector3f::Constant(-1), Eigen::Vector3f(0.45f, 1, 1)));
  EXPECT_EQ(some.size(), 3u);  // 0.0, 0.2, 0.4
}

TEST(Conversions, ParameterValuesBecomeYaml) {
  XmlRpc::XmlRpcValue v;
  v["rig"]["vertical_load_n"] = 1295.5;
  v["rig"]["mode"] = std::string("free");
  v["node"]["lock_step"] = true;
  v["node"]["cloud_stride"] = 3;
  const YAML::Node y = ros_conv::toYaml(v);
  EXPECT_EQ(y["rig"]["vertical_load_n"].as<double>(), 1295.5);
  EXPECT_EQ(y["rig"]["mode"].as<std::string>(), "free");
  EXPECT_TRUE(y["node"]["lock_step"].as<bool>());
  EXPECT_EQ(y["node"]["cloud_stride"].as<int>(), 3);
}

// The node's repeated messages: the first at once, then at most once per period of wall time (not of
// ros::Time, which stands still in a waiting lock-step run).
TEST(WallThrottle, FirstAtOnceThenOncePerPeriod) {
  fedem_terramechanics::WallThrottle t(0.05);
  EXPECT_TRUE(t.due());
  EXPECT_FALSE(t.due());
  ros::WallDuration(0.06).sleep();
  EXPECT_TRUE(t.due());
  EXPECT_FALSE(t.due());
}
