<?xml version="1.0"?>
<!-- The terrain alone, for a vehicle simulated elsewhere (co-simulation, docs/cosim.md):
       roslaunch fedem_terramechanics cosim.launch [config:=SCENE.yaml] [urdf:=ROBOT.urdf]
         [bodies:="[wheel_fl, wheel_fr]"] [masses:="[12.0]"] [period:=0.001] [ns:=fedem]
     Send fedem_terramechanics/BodyStates on /<ns>/body_states, one per exchange; read each answer
     (fedem_terramechanics/BodyWrenches) on /<ns>/body_wrenches. client:=true runs the reference
     client, the single-wheel rig (scripts/cosim_rig_client.py), for one pass at slip:=. -->
<launch>
  <arg name="ns" default="fedem"/>
  <arg name="config" default="$(find fedem_terramechanics)/config/hard_terrain.yaml"/>
  <arg name="urdf" default="$(find fedem_terramechanics)/urdf/single_wheel_rig.urdf"/>
  <!-- the URDF links the terrain carries, and the vertical mass of each (one value: each) [kg] -->
  <arg name="bodies" default="[wheel]"/>
  <arg name="masses" default="[132.0]"/>
  <!-- the exchange period (empty: the scene's cosim.exchange_period_s) [s] -->
  <arg name="period" default=""/>
  <!-- a partner silent this long ends the run, exit 3 (0: wait for ever) [s, wall time] -->
  <arg name="timeout" default="0"/>
  <arg name="bed" default=""/>
  <arg name="engine" default="$(optenv FEDEM_ENGINE auto)"/>
  <arg name="client" default="false"/>
  <arg name="slip" default="0.3"/>
  <arg name="angular_velocity" default="5.0"/>
  <arg name="csv" default=""/>
  <arg name="end_x" default="0.4"/>
  <arg name="max_time" default="30.0"/>

  <group ns="$(arg ns)">
    <param name="robot_description" textfile="$(arg urdf)"/>
    <node name="fedem_terrain" pkg="fedem_terramechanics" type="terrain_node" output="screen"
          clear_params="true" required="true">
      <env name="FEDEM_ENGINE" value="$(arg engine)"/>
      <rosparam command="load" file="$(arg config)"/>
      <rosparam param="cosim/body_links" subst_value="true">$(arg bodies)</rosparam>
      <rosparam param="cosim/vertical_masses_kg" subst_value="true">$(arg masses)</rosparam>
      <param if="$(eval period != '')" name="cosim/exchange_period_s" type="double" value="$(arg period)"/>
      <param name="cosim/timeout_s" type="double" value="$(arg timeout)"/>
      <param if="$(eval bed != '')" name="terrain/dem/bed_file" value="$(arg bed)"/>
    </node>
    <node if="$(arg client)" name="cosim_rig_client" pkg="fedem_terramechanics" type="cosim_rig_client.py"
          output="screen" required="true">
      <param name="slip" value="$(arg slip)"/>
      <param name="angular_velocity" value="$(arg angular_velocity)"/>
      <param name="csv" value="$(arg csv)"/>
      <param name="end_x_m" value="$(arg end_x)"/>
      <param name="max_time_s" value="$(arg max_time)"/>
    </node>
  </group>
</launch>
