<?xml version="1.0"?>
<!-- Single-wheel test rig: a carriage that carries the wheel along x; the wheel spins about y.
     Rigid wheel of radius 0.16 m and width 0.15 m (the size of the LIGGGHTS cross-check, which fits the seed's 480 mm bin with 165 mm either side); 10 kg rim. The vertical
     load (1295 N in the seed) is a scene parameter (rig.vertical_load_n), not the URDF mass. -->
<robot name="single_wheel_rig">
  <link name="carriage">
    <inertial>
      <mass value="20.0"/>
      <inertia ixx="0.5" ixy="0" ixz="0" iyy="0.5" iyz="0" izz="0.5"/>
    </inertial>
    <visual>
      <geometry><box size="0.4 0.05 0.05"/></geometry>
    </visual>
  </link>
  <link name="wheel">
    <inertial>
      <mass value="10.0"/>
      <!-- solid cylinder: izz = m r^2 / 2 about its own axis, ixx = iyy = m (3 r^2 + b^2) / 12 -->
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <inertia ixx="0.08275" ixy="0" ixz="0" iyy="0.08275" iyz="0" izz="0.128"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.16" length="0.15"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.16" length="0.15"/></geometry>
    </collision>
  </link>
  <joint name="wheel_joint" type="continuous">
    <parent link="carriage"/>
    <child link="wheel"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
