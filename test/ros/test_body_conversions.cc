// The co-simulation's messages: a link's pose and twist <-> its wheel frame's kinematics, an exchange's
// bodies checked by name and count, the answers round-trip.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/ros/body_conversions.h"

using namespace fedem_terramechanics;

namespace {
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}
const Eigen::Matrix3d kTurned = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
}  // namespace

TEST(BodyConversions, ALinksPoseIsItsWheelFramesTurnedAndRoundTrips) {
  core::WheelKinematics k;
  k.pose = Eigen::Translation3d(1.0, -2.0, 0.3) *
           Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 1.0, 0.1).normalized());
  k.linear_velocity = Eigen::Vector3d(0.5, 0.1, -0.02);
  k.angular_velocity = Eigen::Vector3d(0.0, 3.0, 0.2);
  geometry_msgs::Pose pose;
  geometry_msgs::Twist twist;
  ros_conv::toPoseTwist(k, kTurned, pose, twist);
  // The link frame is the wheel frame turned back: R_link = R_wheel * kTurned^T.
  const Eigen::Quaterniond q(pose.orientation.w, pose.orientation.x, pose.orientation.y, pose.orientation.z);
  EXPECT_TRUE(q.toRotationMatrix().isApprox(k.pose.linear() * kTurned.transpose(), 1e-14));
  const core::WheelKinematics back = ros_conv::fromPoseTwist(pose, twist, kTurned);
  EXPECT_TRUE(back.pose.isApprox(k.pose, 1e-14));
  EXPECT_EQ(back.linear_velocity, k.linear_velocity);
  EXPECT_EQ(back.angular_velocity, k.angular_velocity);
  // A quaternion a little off unit length is normalised; one far off, or not finite, is refused.
  pose.orientation.w *= 1.0005;
  EXPECT_TRUE(ros_conv::fromPoseTwist(pose, twist, kTurned).pose.linear().isUnitary(1e-12));
  pose.orientation.w *= 1.1;
  EXPECT_NE(errorOf([&] { ros_conv::fromPoseTwist(pose, twist, kTurned); }).find("quaternion of norm"),
            std::string::npos);
  pose.orientation.w = 1.0;
  pose.orientation.x = pose.orientation.y = pose.orientation.z = 0.0;
  twist.angular.y = INFINITY;
  EXPECT_EQ(errorOf([&] { ros_conv::fromPoseTwist(pose, twist, kTurned); }),
            "a pose or twist that is not finite");
}

TEST(BodyConversions, AnExchangesBodiesAreCheckedByNameAndCount) {
  const std::vector<std::string> names{"wheel_fl", "wheel_fr"};
  const std::vector<Eigen::Matrix3d> turns{kTurned, Eigen::Matrix3d::Identity()};
  std::vector<core::WheelKinematics> bodies(2);
  bodies[1].pose.translation() = Eigen::Vector3d(0.0, 0.5, 0.1);
  fedem_terramechanics::BodyStates m = ros_conv::toBodyStatesMsg(bodies, names, turns);
  const std::vector<core::WheelKinematics> back = ros_conv::fromBodyStatesMsg(m, names, turns);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_TRUE(back[0].pose.isApprox(bodies[0].pose, 1e-15));
  EXPECT_TRUE(back[1].pose.isApprox(bodies[1].pose, 1e-15));
  fedem_terramechanics::BodyStates swapped = m;
  std::swap(swapped.names[0], swapped.names[1]);
  EXPECT_EQ(
      errorOf([&] { ros_conv::fromBodyStatesMsg(swapped, names, turns); }),
      "body 0 of the exchange is 'wheel_fr'; the terrain's body 0 is 'wheel_fl' (cosim.body_links, in that "
      "order)");
  fedem_terramechanics::BodyStates short_twists = m;
  short_twists.twists.pop_back();
  EXPECT_EQ(errorOf([&] { ros_conv::fromBodyStatesMsg(short_twists, names, turns); }),
            "an exchange of 2 names, 2 poses and 1 twists; the terrain carries 2 bodies");
  m.poses[1].position.z = NAN;
  EXPECT_EQ(errorOf([&] { ros_conv::fromBodyStatesMsg(m, names, turns); }),
            "body 'wheel_fr' of the exchange has a pose or twist that is not finite");
}

TEST(BodyConversions, TheAnswersRoundTrip) {
  std::vector<core::TerrainForces> f(2);
  f[0].force_n = Eigen::Vector3d(10.0, -2.0, 300.0);
  f[0].torque_nm = Eigen::Vector3d(0.1, -5.0, 0.0);
  f[0].gross_traction_n = 40.0;
  f[0].resistance_n = -30.0;
  f[0].sinkage_m = 0.012;
  f[0].contacts = 17;
  f[1].contacts = 0;
  const fedem_terramechanics::BodyWrenches m = ros_conv::toBodyWrenchesMsg(f, {"a", "b"});
  EXPECT_EQ(m.names, (std::vector<std::string>{"a", "b"}));
  const std::vector<core::TerrainForces> back = ros_conv::fromBodyWrenchesMsg(m);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].force_n, f[0].force_n);
  EXPECT_EQ(back[0].torque_nm, f[0].torque_nm);
  EXPECT_EQ(back[0].gross_traction_n, 40.0);
  EXPECT_EQ(back[0].resistance_n, -30.0);
  EXPECT_EQ(back[0].sinkage_m, 0.012);
  EXPECT_EQ(back[0].contacts, 17);
  fedem_terramechanics::BodyWrenches bad = m;
  bad.sinkage.pop_back();
  EXPECT_NE(errorOf([&] { ros_conv::fromBodyWrenchesMsg(bad); }).find("not all of one length"),
            std::string::npos);
}
