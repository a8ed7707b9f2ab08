<?xml version="1.0"?>
<!-- The simulator on hard terrain with the example controller: slips 0 ... 0.6, one segment each,
     in lock-step; the table is printed (and written to csv) when the sweep is done.
       roslaunch fedem_terramechanics slip_sweep.launch [config:=...] [csv:=/tmp/sweep.csv] -->
<launch>
  <arg name="ns" default="fedem"/>
  <arg name="config" default="$(find fedem_terramechanics)/config/hard_terrain.yaml"/>
  <arg name="urdf" default="$(find fedem_terramechanics)/urdf/single_wheel_rig.urdf"/>
  <arg name="lock_step" default="true"/>
  <arg name="clock" default="/clock"/>
  <arg name="slips" default="[0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6]"/>
  <arg name="segment_time" default="1.0"/>
  <arg name="angular_velocity" default="5.0"/>
  <arg name="csv" default=""/>

  <include file="$(find fedem_terramechanics)/launch/sim.launch">
    <arg name="ns" value="$(arg ns)"/>
    <arg name="config" value="$(arg config)"/>
    <arg name="urdf" value="$(arg urdf)"/>
    <arg name="lock_step" value="$(arg lock_step)"/>
    <arg name="clock" value="$(arg clock)"/>
    <arg name="real_time_factor" value="0.0"/>
    <arg name="required" value="true"/>
  </include>
  <group ns="$(arg ns)">
    <remap from="/clock" to="$(arg clock)"/>
    <node name="slip_sweep" pkg="fedem_terramechanics" type="slip_sweep_controller.py" output="screen"
          required="true">
      <rosparam param="slips" subst_value="true">$(arg slips)</rosparam>
      <param name="segment_time" value="$(arg segment_time)"/>
      <param name="angular_velocity" value="$(arg angular_velocity)"/>
      <param name="csv" value="$(arg csv)"/>
    </node>
  </group>
</launch>
