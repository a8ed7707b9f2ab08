<?xml version="1.0"?>
<!-- A rover on the scene's terrain (docs/rover.md), driven as a ROS mobile base:
       roslaunch fedem_terramechanics rover.launch [config:=SCENE.yaml] [urdf:=ROVER.urdf] [ns:=fedem]
     Drive it with geometry_msgs/Twist on /<ns>/cmd_vel (free-running) or
     fedem_terramechanics/RoverCommand on /<ns>/cmd (either mode; in lock-step each advances one
     control period); read /<ns>/odom, tf odom -> base_link, /<ns>/joint_states and /<ns>/rover_state.
     terrain_node:=/NS/fedem_terrain drives it on a terrain node's terrain (docs/cosim.md). -->
<launch>
  <arg name="ns" default="fedem"/>
  <arg name="frame_prefix" default="$(eval ns + '/' if ns else '')"/>
  <arg name="config" default="$(find fedem_terramechanics)/config/rover_hard_terrain.yaml"/>
  <arg name="urdf" default="$(find fedem_terramechanics)/urdf/rover_4w.urdf"/>
  <arg name="lock_step" default="false"/>
  <!-- free-running: simulated over wall time at most this (1: real time; 0: as fast as it goes) -->
  <arg name="real_time_factor" default="1.0"/>
  <arg name="clock" default="/clock"/>
  <arg name="use_sim_time" default="true"/>
  <arg name="bed" default=""/>
  <arg name="engine" default="$(optenv FEDEM_ENGINE auto)"/>
  <arg name="required" default="false"/>
  <!-- a terrain node's full name: drive on its terrain, through the co-simulation interface
       (docs/cosim.md); empty: the scene's terrain, in this node -->
  <arg name="terrain_node" default=""/>

  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <group ns="$(arg ns)">
    <remap from="clock" to="$(arg clock)"/>
    <remap from="/clock" to="$(arg clock)"/>
    <param name="robot_description" textfile="$(arg urdf)"/>
    <node name="fedem_rover" pkg="fedem_terramechanics" type="rover_node" output="screen" clear_params="true"
          required="$(arg required)">
      <env name="FEDEM_ENGINE" value="$(arg engine)"/>
      <rosparam command="load" file="$(arg config)"/>
      <param name="rover_node/lock_step" value="$(arg lock_step)"/>
      <param name="rover_node/real_time_factor_cap" value="$(arg real_time_factor)"/>
      <param name="rover_node/frame_prefix" value="$(arg frame_prefix)"/>
      <param if="$(eval bed != '')" name="terrain/dem/bed_file" value="$(arg bed)"/>
      <param name="rover_node/terrain_node" value="$(arg terrain_node)"/>
    </node>
  </group>
</launch>
