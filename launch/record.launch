<?xml version="1.0"?>
<!-- The slip sweep (launch/slip_sweep.launch), recorded headless to a rosbag: the simulator's
     topics in its namespace, the clock, tf and /diagnostics.
       roslaunch fedem_terramechanics record.launch bag:=/tmp/run.bag
     (a relative bag path is under $ROS_HOME, where roslaunch starts its nodes) -->
<launch>
  <arg name="ns" default="fedem"/>
  <arg name="bag" default="fedem_run.bag"/>
  <arg name="config" default="$(find fedem_terramechanics)/config/hard_terrain.yaml"/>
  <arg name="clock" default="/clock"/>
  <!-- rosbag keeps the names it is given: the topics are recorded by their full names -->
  <arg name="p" value="$(eval '/' + ns + '/' if ns else '/')"/>
  <arg name="clock_topic" value="$(eval clock if clock.startswith('/') else p + clock)"/>
  <arg name="slips" default="[0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6]"/>
  <arg name="segment_time" default="1.0"/>
  <arg name="csv" default=""/>
  <include file="$(find fedem_terramechanics)/launch/slip_sweep.launch">
    <arg name="ns" value="$(arg ns)"/>
    <arg name="config" value="$(arg config)"/>
    <arg name="clock" value="$(arg clock)"/>
    <arg name="slips" value="$(arg slips)"/>
    <arg name="segment_time" value="$(arg segment_time)"/>
    <arg name="csv" value="$(arg csv)"/>
  </include>
  <group ns="$(arg ns)">
    <!-- 32 KB chunks: a run killed mid-way loses at most its last chunk (rosbag reindex recovers
         the rest of the .bag.active; docs/node.md), where rosbag's default 768 KB loses seconds -->
    <node name="record" pkg="rosbag" type="record" output="log"
          args="--chunksize=32 -O $(arg bag) $(arg clock_topic) $(arg p)wheel_state $(arg p)wheel_wrench $(arg p)joint_states $(arg p)cmd /tf /diagnostics"/>
  </group>
</launch>
