<?xml version="1.0"?>
<!-- The rover driven straight at a set speed by the example controller (scripts/rover_controller.py):
       roslaunch fedem_terramechanics rover_drive.launch [config:=SCENE.yaml] [speed:=0.3]
         [end_x:=1.0] [slip_limit:=0.1] [bag:=FILE.bag]
     slip_limit > 0 makes it slip-aware (it slows down while the wheels' mean slip exceeds the limit).
     Runs as fast as the machine allows on simulated time; ends when the rover reaches end_x. For
     config/rover_sand.yaml make its bed first (make_bed with that scene, docs/rover.md). -->
<launch>
  <arg name="ns" default="fedem"/>
  <arg name="config" default="$(find fedem_terramechanics)/config/rover_hard_terrain.yaml"/>
  <arg name="urdf" default="$(find fedem_terramechanics)/urdf/rover_4w.urdf"/>
  <arg name="speed" default="0.3"/>
  <arg name="end_x" default="1.0"/>
  <arg name="max_time" default="30.0"/>
  <arg name="slip_limit" default="0.0"/>
  <arg name="real_time_factor" default="0.0"/>
  <arg name="bag" default=""/>
  <!-- the launch ends when the controller does -->
  <arg name="required" default="true"/>
  <include file="$(find fedem_terramechanics)/launch/rover.launch">
    <arg name="ns" value="$(arg ns)"/>
    <arg name="config" value="$(arg config)"/>
    <arg name="urdf" value="$(arg urdf)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="required" value="$(arg required)"/>
  </include>
  <group ns="$(arg ns)">
    <node name="rover_controller" pkg="fedem_terramechanics" type="rover_controller.py" output="screen"
          required="$(arg required)">
      <param name="speed" value="$(arg speed)"/>
      <param name="end_x_m" value="$(arg end_x)"/>
      <param name="max_time_s" value="$(arg max_time)"/>
      <param name="slip_limit" value="$(arg slip_limit)"/>
    </node>
    <node if="$(eval bag != '')" name="record" pkg="rosbag" type="record" output="log"
          args="--chunksize=32 -O $(arg bag) /clock odom rover_state joint_states cmd_vel /tf /diagnostics"/>
  </group>
</launch>
