<?xml version="1.0"?>
<!-- Single-wheel test rig with the grousered wheel: the smooth rig's carriage and joint, and a rigid
     wheel whose collision mesh (urdf/meshes/grousered_wheel.stl, written by
     tools/make_grousered_wheel.py) is a 0.15 m rim with 12 grousers 10 mm high and 5 mm thick across
     its 0.15 m width: the grouser tips are at 0.16 m, the smooth wheel's radius, and the wheel's
     radius for slip is the tip radius (the loader takes the mesh's largest distance from the axle).
     The mesh's axle is already its y axis, so the collision element has no rotation. -->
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
      <geometry><mesh filename="package://fedem_terramechanics/urdf/meshes/grousered_wheel.stl"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="package://fedem_terramechanics/urdf/meshes/grousered_wheel.stl"/></geometry>
    </collision>
  </link>
  <joint name="wheel_joint" type="continuous">
    <parent link="carriage"/>
    <child link="wheel"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
