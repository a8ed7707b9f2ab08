<?xml version="1.0"?>
<!-- The simulator alone, free-running in real time: the plain entry point for your own controller.
       roslaunch fedem_terramechanics sim.launch [config:=SCENE.yaml] [urdf:=WHEEL.urdf] [ns:=fedem]
     Drive it with fedem_terramechanics/WheelCommand on /<ns>/cmd, or std_msgs/Float64 on
     /<ns>/cmd_angular_velocity and /<ns>/cmd_linear_velocity; read /<ns>/wheel_state and
     /<ns>/wheel_wrench (docs/node.md). The other launch files include this one. -->
<launch>
  <!-- the namespace of every topic, service and parameter of the simulator -->
  <arg name="ns" default="fedem"/>
  <!-- before the rig's tf frames (carriage, wheel, hub); world stays shared -->
  <arg name="frame_prefix" default="$(eval ns + '/' if ns else '')"/>
  <arg name="config" default="$(find fedem_terramechanics)/config/hard_terrain.yaml"/>
  <arg name="urdf" default="$(find fedem_terramechanics)/urdf/single_wheel_rig.urdf"/>
  <arg name="lock_step" default="false"/>
  <!-- free-running: simulated over wall time at most this (1: real time, for driving by hand;
       0: as fast as the machine allows); lock-step runs are paced by their commands -->
  <arg name="real_time_factor" default="1.0"/>
  <!-- where the simulation's clock goes: /clock for the nodes on /use_sim_time; a relative name
       ("clock") keeps it in the namespace, for several simulators at once -->
  <arg name="clock" default="/clock"/>
  <arg name="use_sim_time" default="true"/>
  <!-- a bed file instead of the scene's terrain.dem.bed_file (a bed made for the same sand and bin) -->
  <arg name="bed" default=""/>
  <!-- where save_state and a diverged run write (relative: under $ROS_HOME/fedem_terramechanics) -->
  <arg name="state_file" default=""/>
  <!-- checkpoints: every checkpoint_period seconds of wall time (the scene's node.checkpoint_period_s
       when empty, 0: none) to checkpoint_file (empty: checkpoints/<ns>/fedem_sim.bin there);
       resume:=true restarts from that file when it exists -->
  <arg name="checkpoint_period" default=""/>
  <arg name="checkpoint_file" default=""/>
  <arg name="resume" default="false"/>
  <!-- where the run's cost profile goes at its end (node.profile_file; empty: the scene's) -->
  <arg name="profile_file" default=""/>
  <!-- the engine build to run: auto (the loader's choice for this CPU), x86-64, x86-64-v3 or
       x86-64-v4 (docs/model.md); FEDEM_ENGINE in the environment when not given -->
  <arg name="engine" default="$(optenv FEDEM_ENGINE auto)"/>
  <arg name="respawn" default="false"/>
  <arg name="required" default="false"/>

  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <group ns="$(arg ns)">
    <remap from="clock" to="$(arg clock)"/>
    <remap from="/clock" to="$(arg clock)"/>
    <param name="robot_description" textfile="$(arg urdf)"/>
    <node name="fedem_sim" pkg="fedem_terramechanics" type="sim_node" output="screen" clear_params="true"
          respawn="$(arg respawn)" required="$(arg required)">
      <env name="FEDEM_ENGINE" value="$(arg engine)"/>
      <rosparam command="load" file="$(arg config)"/>
      <param name="node/lock_step" value="$(arg lock_step)"/>
      <param name="node/real_time_factor_cap" value="$(arg real_time_factor)"/>
      <param name="node/frame_prefix" value="$(arg frame_prefix)"/>
      <param if="$(eval bed != '')" name="terrain/dem/bed_file" value="$(arg bed)"/>
      <param if="$(eval state_file != '')" name="node/state_file" value="$(arg state_file)"/>
      <param if="$(eval checkpoint_period != '')" name="node/checkpoint_period_s" type="double"
             value="$(arg checkpoint_period)"/>
      <param if="$(eval checkpoint_file != '')" name="node/checkpoint_file" value="$(arg checkpoint_file)"/>
      <param name="node/resume" value="$(arg resume)"/>
      <param if="$(eval profile_file != '')" name="node/profile_file" value="$(arg profile_file)"/>
    </node>
  </group>
</launch>
