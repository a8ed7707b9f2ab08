<?xml version="1.0"?>
<!-- The simulator with a wheel URDF and a scene, plus (optionally) the example slip-sweep controller.
     roslaunch fedem_terramechanics sand_bin.launch [config:=...] [urdf:=...] [controller:=false] -->
<launch>
  <arg name="config" default="$(find fedem_terramechanics)/config/hard_terrain.yaml"/>
  <arg name="urdf" default="$(find fedem_terramechanics)/urdf/single_wheel_rig.urdf"/>
  <arg name="controller" default="true"/>
  <arg name="lock_step" default="true"/>
  <arg name="slips" default="[0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6]"/>
  <arg name="segment_time" default="1.0"/>
  <arg name="angular_velocity" default="5.0"/>
  <arg name="csv" default=""/>

  <param name="/use_sim_time" value="true"/>
  <param name="robot_description" textfile="$(arg urdf)"/>

  <node name="fedem_sim" pkg="fedem_terramechanics" type="sim_node" output="screen" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <param name="node/lock_step" value="$(arg lock_step)"/>
  </node>

  <node if="$(arg controller)" name="slip_sweep" pkg="fedem_terramechanics" type="slip_sweep_controller.py"
        output="screen" required="true">
    <rosparam param="slips" subst_value="true">$(arg slips)</rosparam>
    <param name="segment_time" value="$(arg segment_time)"/>
    <param name="angular_velocity" value="$(arg angular_velocity)"/>
    <param name="csv" value="$(arg csv)"/>
  </node>
</launch>
