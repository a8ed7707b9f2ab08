<?xml version="1.0"?>
<!-- A six-wheel rocker-bogie rover of the 40 kg class: a 25 kg chassis (its centre of mass 0.05 m
     above the rocker pivots: without the differential it would topple) on two 2 kg rockers, each carrying a front wheel and a 1 kg bogie with the middle
     and rear wheels; six 1.5 kg wheels of radius 0.10 m and width 0.08 m, track 0.60 m, front wheel
     0.35 m ahead of the pivots, middle 0, rear 0.30 m behind. The rockers and bogies swing freely
     (revolute joints about y, limited, lightly damped); the differential that makes the chassis pitch
     the mean of the two rockers is the right rocker's mimic of the left one, multiplier -1 (DART keeps
     it by driving the right rocker's joint; docs/rover.md). All frames are the chassis's at zero joint
     angles (x forward, y left, z up), axles along y (REP 103); each collision cylinder is turned so
     that its z is the axle. On level ground the statics put 0.3125 of each side's load on its front
     wheel and 0.34375 on each of the other two. -->
<robot name="rover_6w_rocker_bogie">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="25.0"/>
      <!-- a solid box 0.60 x 0.40 x 0.14 m -->
      <inertia ixx="0.374167" ixy="0" ixz="0" iyy="0.790833" iyz="0" izz="1.083333"/>
    </inertial>
    <visual>
      <geometry><box size="0.60 0.40 0.14"/></geometry>
    </visual>
  </link>

  <!-- The rockers: pivots 0.30 m to either side; the front wheel at (0.35, 0, -0.17), the bogie's
       pivot at (-0.15, 0, -0.07); each a 0.5 m bar, its centre of mass half-way, at x = 0.10. -->
  <link name="rocker_left">
    <inertial>
      <origin xyz="0.10 0 -0.085" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.000533" ixy="0" ixz="0" iyy="0.041933" iyz="0" izz="0.041933"/>
    </inertial>
    <visual>
      <origin xyz="0.10 0 -0.085" rpy="0 0 0"/>
      <geometry><box size="0.50 0.04 0.04"/></geometry>
    </visual>
  </link>
  <joint name="rocker_left_joint" type="revolute">
    <parent link="base_link"/>
    <child link="rocker_left"/>
    <origin xyz="0 0.30 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="0.5" effort="1000" velocity="10"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="rocker_right">
    <inertial>
      <origin xyz="0.10 0 -0.085" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.000533" ixy="0" ixz="0" iyy="0.041933" iyz="0" izz="0.041933"/>
    </inertial>
    <visual>
      <origin xyz="0.10 0 -0.085" rpy="0 0 0"/>
      <geometry><box size="0.50 0.04 0.04"/></geometry>
    </visual>
  </link>
  <joint name="rocker_right_joint" type="revolute">
    <parent link="base_link"/>
    <child link="rocker_right"/>
    <origin xyz="0 -0.30 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="0.5" effort="1000" velocity="10"/>
    <dynamics damping="0.5"/>
    <mimic joint="rocker_left_joint" multiplier="-1" offset="0"/>
  </joint>

  <!-- The bogies: each a 0.3 m bar, its centre of mass at its pivot; wheels at (+-0.15, 0, -0.10). -->
  <link name="bogie_left">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.000267" ixy="0" ixz="0" iyy="0.007633" iyz="0" izz="0.007633"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.30 0.04 0.04"/></geometry>
    </visual>
  </link>
  <joint name="bogie_left_joint" type="revolute">
    <parent link="rocker_left"/>
    <child link="bogie_left"/>
    <origin xyz="-0.15 0 -0.07" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="0.6" effort="1000" velocity="10"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="bogie_right">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.000267" ixy="0" ixz="0" iyy="0.007633" iyz="0" izz="0.007633"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.30 0.04 0.04"/></geometry>
    </visual>
  </link>
  <joint name="bogie_right_joint" type="revolute">
    <parent link="rocker_right"/>
    <child link="bogie_right"/>
    <origin xyz="-0.15 0 -0.07" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="0.6" effort="1000" velocity="10"/>
    <dynamics damping="0.5"/>
  </joint>

  <!-- The wheels: 1.5 kg, radius 0.10 m, width 0.08 m (inertia m r^2 / 2 about the axle). -->
  <link name="wheel_fl">
    <inertial>
      <mass value="1.5"/>
      <inertia ixx="0.00455" ixy="0" ixz="0" iyy="0.0075" iyz="0" izz="0.00455"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.10" length="0.08"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.10" length="0.08"/></geometry>
    </collision>
  </link>
  <joint name="wheel_fl_joint" type="continuous">
    <parent link="rocker_left"/>
    <child link="wheel_fl"/>
    <origin xyz="0.35 0 -0.17" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="wheel_ml">
    <inertial>
      <mass value="1.5"/>
      <inertia ixx="0.00455" ixy="0" ixz="0" iyy="0.0075" iyz="0" izz="0.00455"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.10" length="0.08"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.10" length="0.08"/></geometry>
    </collision>
  </link>
  <joint name="wheel_ml_joint" type="continuous">
    <parent link="bogie_left"/>
    <child link="wheel_ml"/>
    <origin xyz="0.15 0 -0.10" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="wheel_rl">
    <inertial>
      <mass value="1.5"/>
      <inertia ixx="0.00455" ixy="0" ixz="0" iyy="0.0075" iyz="0" izz="0.00455"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.10" length="0.08"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.10" length="0.08"/></geometry>
    </collision>
  </link>
  <joint name="wheel_rl_joint" type="continuous">
    <parent link="bogie_left"/>
    <child link="wheel_rl"/>
    <origin xyz="-0.15 0 -0.10" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="wheel_fr">
    <inertial>
      <mass value="1.5"/>
      <inertia ixx="0.00455" ixy="0" ixz="0" iyy="0.0075" iyz="0" izz="0.00455"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.10" length="0.08"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.10" length="0.08"/></geometry>
    </collision>
  </link>
  <joint name="wheel_fr_joint" type="continuous">
    <parent link="rocker_right"/>
    <child link="wheel_fr"/>
    <origin xyz="0.35 0 -0.17" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="wheel_mr">
    <inertial>
      <mass value="1.5"/>
      <inertia ixx="0.00455" ixy="0" ixz="0" iyy="0.0075" iyz="0" izz="0.00455"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.10" length="0.08"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.10" length="0.08"/></geometry>
    </collision>
  </link>
  <joint name="wheel_mr_joint" type="continuous">
    <parent link="bogie_right"/>
    <child link="wheel_mr"/>
    <origin xyz="0.15 0 -0.10" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="wheel_rr">
    <inertial>
      <mass value="1.5"/>
      <inertia ixx="0.00455" ixy="0" ixz="0" iyy="0.0075" iyz="0" izz="0.00455"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.10" length="0.08"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.10" length="0.08"/></geometry>
    </collision>
  </link>
  <joint name="wheel_rr_joint" type="continuous">
    <parent link="bogie_right"/>
    <child link="wheel_rr"/>
    <origin xyz="-0.15 0 -0.10" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
