<?xml version="1.0"?>
<!-- urdf/rover_4w.urdf with grousered wheels: each wheel's collision and visual geometry is the
     grousered wheel's mesh (urdf/meshes/grousered_wheel.stl, twelve grousers; its axle is its y
     axis) scaled by 0.8125, so that its grouser tips are at the cylinder's 0.13 m and its width is
     0.122 m. The rest (masses, inertias, joints) is rover_4w's. -->
<robot name="rover_4w_grousered">
  <link name="base_link">
    <inertial>
      <origin xyz="0.04 0 0" rpy="0 0 0"/>
      <mass value="28.0"/>
      <!-- a solid box 0.60 x 0.36 x 0.14 m: m (b^2 + c^2) / 12 about each axis -->
      <inertia ixx="0.348133" ixy="0" ixz="0" iyy="0.885733" iyz="0" izz="1.142400"/>
    </inertial>
    <visual>
      <geometry><box size="0.60 0.36 0.14"/></geometry>
    </visual>
  </link>

  <link name="wheel_fl">
    <inertial>
      <mass value="3.0"/>
      <inertia ixx="0.015175" ixy="0" ixz="0" iyy="0.02535" iyz="0" izz="0.015175"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://fedem_terramechanics/urdf/meshes/grousered_wheel.stl" scale="0.8125 0.8125 0.8125"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="package://fedem_terramechanics/urdf/meshes/grousered_wheel.stl" scale="0.8125 0.8125 0.8125"/></geometry>
    </collision>
  </link>
  <joint name="wheel_fl_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_fl"/>
    <origin xyz="0.25 0.25 -0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="wheel_fr">
    <inertial>
      <mass value="3.0"/>
      <inertia ixx="0.015175" ixy="0" ixz="0" iyy="0.02535" iyz="0" izz="0.015175"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://fedem_terramechanics/urdf/meshes/grousered_wheel.stl" scale="0.8125 0.8125 0.8125"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="package://fedem_terramechanics/urdf/meshes/grousered_wheel.stl" scale="0.8125 0.8125 0.8125"/></geometry>
    </collision>
  </link>
  <joint name="wheel_fr_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_fr"/>
    <origin xyz="0.25 -0.25 -0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="wheel_rl">
    <inertial>
      <mass value="3.0"/>
      <inertia ixx="0.015175" ixy="0" ixz="0" iyy="0.02535" iyz="0" izz="0.015175"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://fedem_terramechanics/urdf/meshes/grousered_wheel.stl" scale="0.8125 0.8125 0.8125"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="package://fedem_terramechanics/urdf/meshes/grousered_wheel.stl" scale="0.8125 0.8125 0.8125"/></geometry>
    </collision>
  </link>
  <joint name="wheel_rl_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_rl"/>
    <origin xyz="-0.25 0.25 -0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="wheel_rr">
    <inertial>
      <mass value="3.0"/>
      <inertia ixx="0.015175" ixy="0" ixz="0" iyy="0.02535" iyz="0" izz="0.015175"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://fedem_terramechanics/urdf/meshes/grousered_wheel.stl" scale="0.8125 0.8125 0.8125"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="package://fedem_terramechanics/urdf/meshes/grousered_wheel.stl" scale="0.8125 0.8125 0.8125"/></geometry>
    </collision>
  </link>
  <joint name="wheel_rr_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_rr"/>
    <origin xyz="-0.25 -0.25 -0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
