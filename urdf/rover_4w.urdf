<?xml version="1.0"?>
<!-- A four-wheel skid-steer rover of the 40 kg class: a 28 kg chassis (its centre of mass 0.04 m ahead
     of the middle, so that the front axle carries more) on four 3 kg wheels of radius 0.13 m and
     width 0.10 m, wheelbase 0.50 m, track 0.50 m. The wheel links' frames are the chassis's at joint
     angle 0 (x forward, y left, z up), their axles along y (REP 103); each collision cylinder is turned
     so that its z is the axle. -->
<robot name="rover_4w">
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
      <!-- solid cylinder about its centre, axle along y: iyy = m r^2 / 2, ixx = izz = m (3 r^2 + b^2) / 12 -->
      <inertia ixx="0.015175" ixy="0" ixz="0" iyy="0.02535" iyz="0" izz="0.015175"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.13" length="0.10"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.13" length="0.10"/></geometry>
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
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.13" length="0.10"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.13" length="0.10"/></geometry>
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
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.13" length="0.10"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.13" length="0.10"/></geometry>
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
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.13" length="0.10"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.13" length="0.10"/></geometry>
    </collision>
  </link>
  <joint name="wheel_rr_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_rr"/>
    <origin xyz="-0.25 -0.25 -0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
