<?xml version="1.0"?>
<!-- One pass of the seed's experiment at one slip on the sand-bin scene: the simulator in lock-step,
     the pass controller (scripts/pass_controller.py: from the hard strip into the sand) and, when bag
     is set, a rosbag of the run. The scene's bed must exist (make_bed - -config SCENE).
       roslaunch fedem_terramechanics sand_bin.launch slip:=0.3 csv:=/tmp/pass.csv [bag:=/tmp/pass.bag]
     scripts/sand_sweep.py runs one of these per slip. -->
<launch>
  <arg name="ns" default="fedem"/>
  <arg name="config" default="$(find fedem_terramechanics)/config/sand_bin_small.yaml"/>
  <arg name="urdf" default="$(find fedem_terramechanics)/urdf/single_wheel_rig.urdf"/>
  <arg name="clock" default="/clock"/>
  <!-- rosbag keeps the names it is given: the topics are recorded by their full names -->
  <arg name="p" value="$(eval '/' + ns + '/' if ns else '/')"/>
  <arg name="clock_topic" value="$(eval clock if clock.startswith('/') else p + clock)"/>
  <arg name="slip" default="0.3"/>
  <arg name="angular_velocity" default="5.0"/>
  <arg name="end_x" default="0.35"/>
  <arg name="max_time" default="30.0"/>
  <arg name="csv" default=""/>
  <arg name="bag" default=""/>
  <arg name="state_file" default="pass_state.bin"/>
  <!-- checkpoints (sim.launch); resume:=true continues a killed pass from its checkpoint and the
       controller's journal (<csv>.partial) -->
  <arg name="checkpoint_period" default=""/>
  <!-- beside the CSV by default, so that passes run side by side never share one -->
  <arg name="checkpoint_file" default="$(eval csv + '.checkpoint.bin' if csv else '')"/>
  <arg name="resume" default="false"/>
  <!-- the pass's cost profile (node.profile_file), beside the CSV by default -->
  <arg name="profile_file" default="$(eval csv + '.profile.csv' if csv else '')"/>
  <!-- bed:=FILE replaces the scene's terrain.dem.bed_file (a bed made for the same sand and bin) -->
  <arg name="bed" default=""/>
  <!-- region:=true moves only the sand from region_behind behind to region_ahead ahead of the wheel -->
  <arg name="region" default="false"/>
  <arg name="region_behind" default="0.2"/>
  <arg name="region_ahead" default="0.3"/>

  <include file="$(find fedem_terramechanics)/launch/sim.launch">
    <arg name="ns" value="$(arg ns)"/>
    <arg name="config" value="$(arg config)"/>
    <arg name="urdf" value="$(arg urdf)"/>
    <arg name="lock_step" value="true"/>
    <arg name="clock" value="$(arg clock)"/>
    <arg name="real_time_factor" value="0.0"/>
    <arg name="bed" value="$(arg bed)"/>
    <arg name="state_file" value="$(arg state_file)"/>
    <arg name="checkpoint_period" value="$(arg checkpoint_period)"/>
    <arg name="checkpoint_file" value="$(arg checkpoint_file)"/>
    <arg name="resume" value="$(arg resume)"/>
    <arg name="profile_file" value="$(arg profile_file)"/>
    <arg name="required" value="true"/>
  </include>
  <group ns="$(arg ns)">
    <remap from="clock" to="$(arg clock)"/>
    <remap from="/clock" to="$(arg clock)"/>
    <group if="$(arg region)">
      <param name="fedem_sim/terrain/dem/active_region/enabled" value="true"/>
      <param name="fedem_sim/terrain/dem/active_region/behind_m" value="$(arg region_behind)"/>
      <param name="fedem_sim/terrain/dem/active_region/ahead_m" value="$(arg region_ahead)"/>
    </group>
    <node name="pass_controller" pkg="fedem_terramechanics" type="pass_controller.py" output="screen"
          required="true">
      <param name="slip" value="$(arg slip)"/>
      <param name="angular_velocity" value="$(arg angular_velocity)"/>
      <param name="end_x_m" value="$(arg end_x)"/>
      <param name="max_time_s" value="$(arg max_time)"/>
      <param name="csv" value="$(arg csv)"/>
      <param name="resume" value="$(arg resume)"/>
    </node>
    <!-- 32 KB chunks: a run killed mid-way loses at most its last chunk (rosbag reindex recovers
         the rest of the .bag.active; docs/node.md), where rosbag's default 768 KB loses seconds -->
    <node if="$(eval bag != '')" name="record" pkg="rosbag" type="record" output="log"
          args="--chunksize=32 -O $(arg bag) $(arg clock_topic) $(arg p)wheel_state $(arg p)wheel_wrench $(arg p)joint_states $(arg p)cmd /tf /diagnostics"/>
  </group>
</launch>
