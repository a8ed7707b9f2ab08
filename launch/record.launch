<?xml version="1.0"?>
<!-- The sand-bin run with its controller, recorded headless to a rosbag.
     roslaunch fedem_terramechanics record.launch bag:=/tmp/run.bag -->
<launch>
  <arg name="bag" default="$(env HOME)/fedem_run.bag"/>
  <arg name="config" default="$(find fedem_terramechanics)/config/hard_terrain.yaml"/>
  <arg name="slips" default="[0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6]"/>
  <arg name="segment_time" default="1.0"/>
  <arg name="csv" default=""/>
  <include file="$(find fedem_terramechanics)/launch/sand_bin.launch">
    <arg name="config" value="$(arg config)"/>
    <arg name="slips" value="$(arg slips)"/>
    <arg name="segment_time" value="$(arg segment_time)"/>
    <arg name="csv" value="$(arg csv)"/>
  </include>
  <node name="record" pkg="rosbag" type="record" output="log"
        args="-O $(arg bag) /clock /wheel_state /wheel_wrench /sinkage /joint_states /tf /diagnostics /cmd"/>
</launch>
