<?xml version="1.0"?>
<package format="2">
  <name>fedem_terramechanics</name>
  <version>0.1.0</version>
  <description>
    Coupled finite-element / discrete-element (FE-DEM) simulation of a rigid wheel driving through a
    bin of sand, as a ROS 1 node that is the simulation clock: it loads the wheel from URDF, takes
    commanded wheel angular and carriage linear velocity, and publishes the terrain wrench, sinkage
    and particle cloud.
  </description>
  <maintainer email="dev@fedem-terramechanics.invalid">fedem_terramechanics developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>python3-setuptools</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <build_depend>cli11</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <!-- the installed headers include Eigen and yaml-cpp -->
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>urdfdom</depend>
  <depend>dartsim</depend>
  <depend>libconsole-bridge-dev</depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>xmlrpcpp</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>nav_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>rospkg</test_depend>
  <test_depend>gtest</test_depend>
</package>
