<?xml version="1.0"?>
<!-- One pass of the seed's experiment at one slip: the simulator on a sand-bin scene, the pass
     controller (scripts/pass_controller.py) and, when bag is set, a rosbag of the run.
     roslaunch fedem_terramechanics pass.launch slip:=0.3 csv:=/tmp/pass.csv [bag:=/tmp/pass.bag]
     scripts/sand_sweep.py runs one of these per slip. -->
<launch>
  <arg name="config" default="$(find fedem_terramechanics)/config/sand_bin_small.yaml"/>
  <arg name="urdf" default="$(find fedem_terramechanics)/urdf/single_wheel_rig.urdf"/>
  <arg name="slip" default="0.3"/>
  <arg name="angular_velocity" default="5.0"/>
  <arg name="end_x" default="0.35"/>
  <arg name="max_time" default="30.0"/>
  <arg name="csv" default=""/>
  <arg name="bag" default=""/>
  <arg name="state_file" default="$(env HOME)/fedem_pass_state.bin"/>
  <!-- bed:=FILE replaces the scene's terrain.dem.bed_file (a bed made for the same sand and bin) -->
  <arg name="bed" default=""/>
  <!-- region:=true moves only the sand from region_behind behind to region_ahead ahead of the wheel -->
  <arg name="region" default="false"/>
  <arg name="region_behind" default="0.2"/>
  <arg name="region_ahead" default="0.3"/>

  <param name="/use_sim_time" value="true"/>
  <param name="robot_description" textfile="$(arg urdf)"/>

  <node name="fedem_sim" pkg="fedem_terramechanics" type="sim_node" output="screen" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <param name="node/lock_step" value="true"/>
    <param name="node/state_file" value="$(arg state_file)"/>
    <param if="$(eval bed != '')" name="terrain/dem/bed_file" value="$(arg bed)"/>
    <param if="$(arg region)" name="terrain/dem/active_region/enabled" value="true"/>
    <param if="$(arg region)" name="terrain/dem/active_region/behind_m" value="$(arg region_behind)"/>
    <param if="$(arg region)" name="terrain/dem/active_region/ahead_m" value="$(arg region_ahead)"/>
  </node>

  <node name="pass_controller" pkg="fedem_terramechanics" type="pass_controller.py" output="screen"
        required="true">
    <param name="slip" value="$(arg slip)"/>
    <param name="angular_velocity" value="$(arg angular_velocity)"/>
    <param name="end_x_m" value="$(arg end_x)"/>
    <param name="max_time_s" value="$(arg max_time)"/>
    <param name="csv" value="$(arg csv)"/>
  </node>

  <node if="$(eval bag != '')" name="record" pkg="rosbag" type="record" output="log"
        args="-O $(arg bag) /clock /wheel_state /wheel_wrench /sinkage /joint_states /tf /diagnostics /cmd"/>
</launch>
