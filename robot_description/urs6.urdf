<?xml version="1.0"?>
<!-- Generated from urs6.yaml by urs6_pin.description.urdf; do not edit: run `urs6 urdf` -->
<robot name="urs6">
  <link name="base">
    <visual name="motor1">
      <origin xyz="0.129180816902 -0.099131402881 0" rpy="2.022035880609 -0.2750695273 -1.878881517058"/>
      <geometry><cylinder radius="0.045" length="0.035"/></geometry>
      <material name="motor"><color rgba="0.12 0.12 0.14 1"/></material>
    </visual>
    <visual name="motor2">
      <origin xyz="0.129180816902 0.099131402881 0" rpy="1.119556772981 -0.2750695273 1.878881517058"/>
      <geometry><cylinder radius="0.045" length="0.035"/></geometry>
      <material name="motor"><color rgba="0.12 0.12 0.14 1"/></material>
    </visual>
    <visual name="motor3">
      <origin xyz="0.021259904757 0.161439570559 0" rpy="2.022035880609 -0.2750695273 0.215513585335"/>
      <geometry><cylinder radius="0.045" length="0.035"/></geometry>
      <material name="motor"><color rgba="0.12 0.12 0.14 1"/></material>
    </visual>
    <visual name="motor4">
      <origin xyz="-0.150440721658 0.062308167678 0" rpy="1.119556772981 -0.2750695273 -2.309908687728"/>
      <geometry><cylinder radius="0.045" length="0.035"/></geometry>
      <material name="motor"><color rgba="0.12 0.12 0.14 1"/></material>
    </visual>
    <visual name="motor5">
      <origin xyz="-0.150440721658 -0.062308167678 0" rpy="2.022035880609 -0.2750695273 2.309908687728"/>
      <geometry><cylinder radius="0.045" length="0.035"/></geometry>
      <material name="motor"><color rgba="0.12 0.12 0.14 1"/></material>
    </visual>
    <visual name="motor6">
      <origin xyz="0.021259904757 -0.161439570559 0" rpy="1.119556772981 -0.2750695273 -0.215513585335"/>
      <geometry><cylinder radius="0.045" length="0.035"/></geometry>
      <material name="motor"><color rgba="0.12 0.12 0.14 1"/></material>
    </visual>
    <visual name="base_plate">
      <origin xyz="0 0 -0.0521896212724" rpy="0 0 0"/>
      <geometry><cylinder radius="0.213" length="0.008"/></geometry>
      <material name="base"><color rgba="0.3 0.3 0.35 1"/></material>
    </visual>
    <collision name="motor1">
      <origin xyz="0.129180816902 -0.099131402881 0" rpy="2.022035880609 -0.2750695273 -1.878881517058"/>
      <geometry><cylinder radius="0.045" length="0.035"/></geometry>
    </collision>
    <collision name="motor2">
      <origin xyz="0.129180816902 0.099131402881 0" rpy="1.119556772981 -0.2750695273 1.878881517058"/>
      <geometry><cylinder radius="0.045" length="0.035"/></geometry>
    </collision>
    <collision name="motor3">
      <origin xyz="0.021259904757 0.161439570559 0" rpy="2.022035880609 -0.2750695273 0.215513585335"/>
      <geometry><cylinder radius="0.045" length="0.035"/></geometry>
    </collision>
    <collision name="motor4">
      <origin xyz="-0.150440721658 0.062308167678 0" rpy="1.119556772981 -0.2750695273 -2.309908687728"/>
      <geometry><cylinder radius="0.045" length="0.035"/></geometry>
    </collision>
    <collision name="motor5">
      <origin xyz="-0.150440721658 -0.062308167678 0" rpy="2.022035880609 -0.2750695273 2.309908687728"/>
      <geometry><cylinder radius="0.045" length="0.035"/></geometry>
    </collision>
    <collision name="motor6">
      <origin xyz="0.021259904757 -0.161439570559 0" rpy="1.119556772981 -0.2750695273 -0.215513585335"/>
      <geometry><cylinder radius="0.045" length="0.035"/></geometry>
    </collision>
    <collision name="base_plate">
      <origin xyz="0 0 -0.0521896212724" rpy="0 0 0"/>
      <geometry><cylinder radius="0.213" length="0.008"/></geometry>
    </collision>
  </link>
  <joint name="platform_free" type="floating">
    <parent link="base"/>
    <child link="platform"/>
    <origin xyz="0 0 0.499999580396" rpy="0 0 0"/>
  </joint>
  <link name="platform">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="0.00001445" ixy="0" ixz="0" iyy="0.00001445" iyz="0" izz="0.0000289"/>
    </inertial>
    <visual name="platform">
      <origin xyz="0 0 0.003" rpy="0 0 0"/>
      <geometry><cylinder radius="0.034" length="0.006"/></geometry>
      <material name="platform"><color rgba="0.2 0.42 0.78 1"/></material>
    </visual>
    <visual name="tool">
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.005" length="0.05"/></geometry>
      <material name="tool"><color rgba="0.92 0.55 0.1 1"/></material>
    </visual>
    <visual name="marker_bracket">
      <origin xyz="-0.0505 0 0.008" rpy="0 0 3.14159265359"/>
      <geometry><box size="0.045 0.02 0.004"/></geometry>
      <material name="bracket"><color rgba="0.72 0.74 0.78 1"/></material>
    </visual>
    <visual name="marker_plate">
      <origin xyz="-0.0715 0 0.046" rpy="1.570796326795 0 -1.570796326795"/>
      <geometry><box size="0.072 0.072 0.003"/></geometry>
      <material name="marker"><color rgba="1 1 1 1"/></material>
    </visual>
    <collision name="platform">
      <origin xyz="0 0 0.003" rpy="0 0 0"/>
      <geometry><cylinder radius="0.034" length="0.006"/></geometry>
    </collision>
    <collision name="tool">
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.005" length="0.05"/></geometry>
    </collision>
    <collision name="marker_bracket">
      <origin xyz="-0.0505 0 0.008" rpy="0 0 3.14159265359"/>
      <geometry><box size="0.045 0.02 0.004"/></geometry>
    </collision>
    <collision name="marker_plate">
      <origin xyz="-0.0715 0 0.046" rpy="1.570796326795 0 -1.570796326795"/>
      <geometry><box size="0.072 0.072 0.003"/></geometry>
    </collision>
  </link>
  <!-- leg 1 -->
  <joint name="leg1_motor" type="revolute">
    <parent link="base"/>
    <child link="leg1_yoke"/>
    <origin xyz="0.129180816902 -0.099131402881 0" rpy="2.022035880609 -0.2750695273 -1.878881517058"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.907571211037" upper="1.570796326795" effort="2.5" velocity="20"/>
  </joint>
  <link name="leg1_yoke">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.004"/>
      <inertia ixx="2e-7" ixy="0" ixz="0" iyy="2e-7" iyz="0" izz="2e-7"/>
    </inertial>
    <visual name="yoke1_motor_pin">
      <origin xyz="0 0 0" rpy="0 0 -1.570796326795"/>
      <geometry><cylinder radius="0.0025" length="0.02"/></geometry>
      <material name="yoke"><color rgba="0.55 0.56 0.6 1"/></material>
    </visual>
    <visual name="yoke1_spin_pin">
      <origin xyz="0 0 0" rpy="0 1.570796326795 0"/>
      <geometry><cylinder radius="0.0025" length="0.02"/></geometry>
      <material name="yoke"><color rgba="0.55 0.56 0.6 1"/></material>
    </visual>
    <collision name="yoke1_motor_pin">
      <origin xyz="0 0 0" rpy="0 0 -1.570796326795"/>
      <geometry><cylinder radius="0.0025" length="0.02"/></geometry>
    </collision>
    <collision name="yoke1_spin_pin">
      <origin xyz="0 0 0" rpy="0 1.570796326795 0"/>
      <geometry><cylinder radius="0.0025" length="0.02"/></geometry>
    </collision>
  </link>
  <joint name="leg1_spin" type="revolute">
    <parent link="leg1_yoke"/>
    <child link="leg1_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.570796326795" upper="1.570796326795" effort="0" velocity="20"/>
  </joint>
  <link name="leg1_proximal">
    <inertial>
      <origin xyz="0.0392137561092 0 0" rpy="0 0 0"/>
      <mass value="0.018"/>
      <inertia ixx="4.1e-7" ixy="0" ixz="0" iyy="0.000009226311" iyz="0" izz="0.000009226311"/>
    </inertial>
    <visual name="leg1_proximal_cylinder">
      <origin xyz="0.0392137561092 0 0" rpy="0 1.570796326795 0"/>
      <geometry><cylinder radius="0.005" length="0.0784275122184"/></geometry>
      <material name="proximal"><color rgba="0.72 0.74 0.78 1"/></material>
    </visual>
    <visual name="leg1_proximal_end0">
      <origin xyz="0 0 0" rpy="0 1.570796326795 0"/>
      <geometry><sphere radius="0.005"/></geometry>
      <material name="proximal"><color rgba="0.72 0.74 0.78 1"/></material>
    </visual>
    <visual name="leg1_proximal_end1">
      <origin xyz="0.0784275122184 0 0" rpy="0 1.570796326795 0"/>
      <geometry><sphere radius="0.005"/></geometry>
      <material name="proximal"><color rgba="0.72 0.74 0.78 1"/></material>
    </visual>
    <collision name="leg1_proximal">
      <origin xyz="0.0392137561092 0 0" rpy="0 1.570796326795 0"/>
      <geometry><cylinder radius="0.005" length="0.0784275122184"/></geometry>
    </collision>
    <collision_checking><capsule name="leg1_proximal"/></collision_checking>
  </link>
  <joint name="leg1_elbow" type="revolute">
    <parent link="leg1_proximal"/>
    <child link="leg1_distal"/>
    <origin xyz="0.0784275122184 0 0" rpy="0 0 0"/>
    <axis xyz="0 0.193833329145 0.981034474681"/>
    <limit lower="-1.303941559543" upper="1.314052318449" effort="0" velocity="20"/>
  </joint>
  <link name="leg1_distal">
    <inertial>
      <origin xyz="0.001297773314 0.251840544688 -0.049758792836" rpy="0 0 0"/>
      <mass value="0.018"/>
      <inertia ixx="0.000658995961678" ixy="-0.000003267575389" ixz="6.45609336e-7" iyy="0.000024920576795" iyz="0.000125284288963" izz="0.000634259061527"/>
    </inertial>
    <visual name="leg1_distal_cylinder">
      <origin xyz="0.001297773314 0.251840544688 -0.049758792836" rpy="3.136537274137 -1.375728241793 1.570796326795"/>
      <geometry><cylinder radius="0.004" length="0.513424898612"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <visual name="leg1_distal_end0">
      <origin xyz="0 0 0" rpy="3.136537274137 -1.375728241793 1.570796326795"/>
      <geometry><sphere radius="0.004"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <visual name="leg1_distal_end1">
      <origin xyz="0.002595546627 0.503681089375 -0.099517585672" rpy="3.136537274137 -1.375728241793 1.570796326795"/>
      <geometry><sphere radius="0.004"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <collision name="leg1_distal">
      <origin xyz="0.001297773314 0.251840544688 -0.049758792836" rpy="3.136537274137 -1.375728241793 1.570796326795"/>
      <geometry><cylinder radius="0.004" length="0.513424898612"/></geometry>
    </collision>
    <collision_checking><capsule name="leg1_distal"/></collision_checking>
  </link>
  <joint name="leg1_tip_fixed" type="fixed">
    <parent link="leg1_distal"/>
    <child link="leg1_tip"/>
    <origin xyz="0.002595546627 0.503681089375 -0.099517585672" rpy="0 0 0"/>
  </joint>
  <link name="leg1_tip"/>
  <joint name="leg1_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg1_ball"/>
    <origin xyz="0.0224778549515 -0.0054402974778 0" rpy="0 0 0"/>
  </joint>
  <link name="leg1_ball"/>
  <!-- leg 2 -->
  <joint name="leg2_motor" type="revolute">
    <parent link="base"/>
    <child link="leg2_yoke"/>
    <origin xyz="0.129180816902 0.099131402881 0" rpy="1.119556772981 -0.2750695273 1.878881517058"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.907571211037" upper="1.570796326795" effort="2.5" velocity="20"/>
  </joint>
  <link name="leg2_yoke">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.004"/>
      <inertia ixx="2e-7" ixy="0" ixz="0" iyy="2e-7" iyz="0" izz="2e-7"/>
    </inertial>
    <visual name="yoke2_motor_pin">
      <origin xyz="0 0 0" rpy="0 0 -1.570796326795"/>
      <geometry><cylinder radius="0.0025" length="0.02"/></geometry>
      <material name="yoke"><color rgba="0.55 0.56 0.6 1"/></material>
    </visual>
    <visual name="yoke2_spin_pin">
      <origin xyz="0 0 0" rpy="0 1.570796326795 0"/>
      <geometry><cylinder radius="0.0025" length="0.02"/></geometry>
      <material name="yoke"><color rgba="0.55 0.56 0.6 1"/></material>
    </visual>
    <collision name="yoke2_motor_pin">
      <origin xyz="0 0 0" rpy="0 0 -1.570796326795"/>
      <geometry><cylinder radius="0.0025" length="0.02"/></geometry>
    </collision>
    <collision name="yoke2_spin_pin">
      <origin xyz="0 0 0" rpy="0 1.570796326795 0"/>
      <geometry><cylinder radius="0.0025" length="0.02"/></geometry>
    </collision>
  </link>
  <joint name="leg2_spin" type="revolute">
    <parent link="leg2_yoke"/>
    <child link="leg2_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.570796326795" upper="1.570796326795" effort="0" velocity="20"/>
  </joint>
  <link name="leg2_proximal">
    <inertial>
      <origin xyz="0.0392137561092 0 0" rpy="0 0 0"/>
      <mass value="0.018"/>
      <inertia ixx="4.1e-7" ixy="0" ixz="0" iyy="0.000009226311" iyz="0" izz="0.000009226311"/>
    </inertial>
    <visual name="leg2_proximal_cylinder">
      <origin xyz="0.0392137561092 0 0" rpy="0 1.570796326795 0"/>
      <geometry><cylinder radius="0.005" length="0.0784275122184"/></geometry>
      <material name="proximal"><color rgba="0.72 0.74 0.78 1"/></material>
    </visual>
    <visual name="leg2_proximal_end0">
      <origin xyz="0 0 0" rpy="0 1.570796326795 0"/>
      <geometry><sphere radius="0.005"/></geometry>
      <material name="proximal"><color rgba="0.72 0.74 0.78 1"/></material>
    </visual>
    <visual name="leg2_proximal_end1">
      <origin xyz="0.0784275122184 0 0" rpy="0 1.570796326795 0"/>
      <geometry><sphere radius="0.005"/></geometry>
      <material name="proximal"><color rgba="0.72 0.74 0.78 1"/></material>
    </visual>
    <collision name="leg2_proximal">
      <origin xyz="0.0392137561092 0 0" rpy="0 1.570796326795 0"/>
      <geometry><cylinder radius="0.005" length="0.0784275122184"/></geometry>
    </collision>
    <collision_checking><capsule name="leg2_proximal"/></collision_checking>
  </link>
  <joint name="leg2_elbow" type="revolute">
    <parent link="leg2_proximal"/>
    <child link="leg2_distal"/>
    <origin xyz="0.0784275122184 0 0" rpy="0 0 0"/>
    <axis xyz="0 -0.193833329145 0.981034474681"/>
    <limit lower="-1.303941559543" upper="1.314052318449" effort="0" velocity="20"/>
  </joint>
  <link name="leg2_distal">
    <inertial>
      <origin xyz="0.001297773314 0.251840544688 0.049758792836" rpy="0 0 0"/>
      <mass value="0.018"/>
      <inertia ixx="0.000658995961678" ixy="-0.000003267575389" ixz="-6.45609336e-7" iyy="0.000024920576795" iyz="-0.000125284288963" izz="0.000634259061527"/>
    </inertial>
    <visual name="leg2_distal_cylinder">
      <origin xyz="0.001297773314 0.251840544688 0.049758792836" rpy="-0.005055379453 -1.375728241793 -1.570796326795"/>
      <geometry><cylinder radius="0.004" length="0.513424898612"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <visual name="leg2_distal_end0">
      <origin xyz="0 0 0" rpy="-0.005055379453 -1.375728241793 -1.570796326795"/>
      <geometry><sphere radius="0.004"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <visual name="leg2_distal_end1">
      <origin xyz="0.002595546627 0.503681089375 0.099517585672" rpy="-0.005055379453 -1.375728241793 -1.570796326795"/>
      <geometry><sphere radius="0.004"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <collision name="leg2_distal">
      <origin xyz="0.001297773314 0.251840544688 0.049758792836" rpy="-0.005055379453 -1.375728241793 -1.570796326795"/>
      <geometry><cylinder radius="0.004" length="0.513424898612"/></geometry>
    </collision>
    <collision_checking><capsule name="leg2_distal"/></collision_checking>
  </link>
  <joint name="leg2_tip_fixed" type="fixed">
    <parent link="leg2_distal"/>
    <child link="leg2_tip"/>
    <origin xyz="0.002595546627 0.503681089375 0.099517585672" rpy="0 0 0"/>
  </joint>
  <link name="leg2_tip"/>
  <joint name="leg2_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg2_ball"/>
    <origin xyz="0.0224778549515 0.0054402974778 0" rpy="0 0 0"/>
  </joint>
  <link name="leg2_ball"/>
  <!-- leg 3 -->
  <joint name="leg3_motor" type="revolute">
    <parent link="base"/>
    <child link="leg3_yoke"/>
    <origin xyz="0.021259904757 0.161439570559 0" rpy="2.022035880609 -0.2750695273 0.215513585335"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.907571211037" upper="1.570796326795" effort="2.5" velocity="20"/>
  </joint>
  <link name="leg3_yoke">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.004"/>
      <inertia ixx="2e-7" ixy="0" ixz="0" iyy="2e-7" iyz="0" izz="2e-7"/>
    </inertial>
    <visual name="yoke3_motor_pin">
      <origin xyz="0 0 0" rpy="0 0 -1.570796326795"/>
      <geometry><cylinder radius="0.0025" length="0.02"/></geometry>
      <material name="yoke"><color rgba="0.55 0.56 0.6 1"/></material>
    </visual>
    <visual name="yoke3_spin_pin">
      <origin xyz="0 0 0" rpy="0 1.570796326795 0"/>
      <geometry><cylinder radius="0.0025" length="0.02"/></geometry>
      <material name="yoke"><color rgba="0.55 0.56 0.6 1"/></material>
    </visual>
    <collision name="yoke3_motor_pin">
      <origin xyz="0 0 0" rpy="0 0 -1.570796326795"/>
      <geometry><cylinder radius="0.0025" length="0.02"/></geometry>
    </collision>
    <collision name="yoke3_spin_pin">
      <origin xyz="0 0 0" rpy="0 1.570796326795 0"/>
      <geometry><cylinder radius="0.0025" length="0.02"/></geometry>
    </collision>
  </link>
  <joint name="leg3_spin" type="revolute">
    <parent link="leg3_yoke"/>
    <child link="leg3_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.570796326795" upper="1.570796326795" effort="0" velocity="20"/>
  </joint>
  <link name="leg3_proximal">
    <inertial>
      <origin xyz="0.0392137561092 0 0" rpy="0 0 0"/>
      <mass value="0.018"/>
      <inertia ixx="4.1e-7" ixy="0" ixz="0" iyy="0.000009226311" iyz="0" izz="0.000009226311"/>
    </inertial>
    <visual name="leg3_proximal_cylinder">
      <origin xyz="0.0392137561092 0 0" rpy="0 1.570796326795 0"/>
      <geometry><cylinder radius="0.005" length="0.0784275122184"/></geometry>
      <material name="proximal"><color rgba="0.72 0.74 0.78 1"/></material>
    </visual>
    <visual name="leg3_proximal_end0">
      <origin xyz="0 0 0" rpy="0 1.570796326795 0"/>
      <geometry><sphere radius="0.005"/></geometry>
      <material name="proximal"><color rgba="0.72 0.74 0.78 1"/></material>
    </visual>
    <visual name="leg3_proximal_end1">
      <origin xyz="0.0784275122184 0 0" rpy="0 1.570796326795 0"/>
      <geometry><sphere radius="0.005"/></geometry>
      <material name="proximal"><color rgba="0.72 0.74 0.78 1"/></material>
    </visual>
    <collision name="leg3_proximal">
      <origin xyz="0.0392137561092 0 0" rpy="0 1.570796326795 0"/>
      <geometry><cylinder radius="0.005" length="0.0784275122184"/></geometry>
    </collision>
    <collision_checking><capsule name="leg3_proximal"/></collision_checking>
  </link>
  <joint name="leg3_elbow" type="revolute">
    <parent link="leg3_proximal"/>
    <child link="leg3_distal"/>
    <origin xyz="0.0784275122184 0 0" rpy="0 0 0"/>
    <axis xyz="0 0.193833329145 0.981034474681"/>
    <limit lower="-1.303941559543" upper="1.314052318449" effort="0" velocity="20"/>
  </joint>
  <link name="leg3_distal">
    <inertial>
      <origin xyz="0.001297773314 0.251840544688 -0.049758792836" rpy="0 0 0"/>
      <mass value="0.018"/>
      <inertia ixx="0.000658995961678" ixy="-0.000003267575389" ixz="6.45609336e-7" iyy="0.000024920576795" iyz="0.000125284288963" izz="0.000634259061527"/>
    </inertial>
    <visual name="leg3_distal_cylinder">
      <origin xyz="0.001297773314 0.251840544688 -0.049758792836" rpy="3.136537274137 -1.375728241793 1.570796326795"/>
      <geometry><cylinder radius="0.004" length="0.513424898612"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <visual name="leg3_distal_end0">
      <origin xyz="0 0 0" rpy="3.136537274137 -1.375728241793 1.570796326795"/>
      <geometry><sphere radius="0.004"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <visual name="leg3_distal_end1">
      <origin xyz="0.002595546627 0.503681089375 -0.099517585672" rpy="3.136537274137 -1.375728241793 1.570796326795"/>
      <geometry><sphere radius="0.004"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <collision name="leg3_distal">
      <origin xyz="0.001297773314 0.251840544688 -0.049758792836" rpy="3.136537274137 -1.375728241793 1.570796326795"/>
      <geometry><cylinder radius="0.004" length="0.513424898612"/></geometry>
    </collision>
    <collision_checking><capsule name="leg3_distal"/></collision_checking>
  </link>
  <joint name="leg3_tip_fixed" type="fixed">
    <parent link="leg3_distal"/>
    <child link="leg3_tip"/>
    <origin xyz="0.002595546627 0.503681089375 -0.099517585672" rpy="0 0 0"/>
  </joint>
  <link name="leg3_tip"/>
  <joint name="leg3_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg3_ball"/>
    <origin xyz="-0.0065274916558 0.0221865421495 0" rpy="0 0 0"/>
  </joint>
  <link name="leg3_ball"/>
  <!-- leg 4 -->
  <joint name="leg4_motor" type="revolute">
    <parent link="base"/>
    <child link="leg4_yoke"/>
    <origin xyz="-0.150440721658 0.062308167678 0" rpy="1.119556772981 -0.2750695273 -2.309908687728"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.907571211037" upper="1.570796326795" effort="2.5" velocity="20"/>
  </joint>
  <link name="leg4_yoke">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.004"/>
      <inertia ixx="2e-7" ixy="0" ixz="0" iyy="2e-7" iyz="0" izz="2e-7"/>
    </inertial>
    <visual name="yoke4_motor_pin">
      <origin xyz="0 0 0" rpy="0 0 -1.570796326795"/>
      <geometry><cylinder radius="0.0025" length="0.02"/></geometry>
      <material name="yoke"><color rgba="0.55 0.56 0.6 1"/></material>
    </visual>
    <visual name="yoke4_spin_pin">
      <origin xyz="0 0 0" rpy="0 1.570796326795 0"/>
      <geometry><cylinder radius="0.0025" length="0.02"/></geometry>
      <material name="yoke"><color rgba="0.55 0.56 0.6 1"/></material>
    </visual>
    <collision name="yoke4_motor_pin">
      <origin xyz="0 0 0" rpy="0 0 -1.570796326795"/>
      <geometry><cylinder radius="0.0025" length="0.02"/></geometry>
    </collision>
    <collision name="yoke4_spin_pin">
      <origin xyz="0 0 0" rpy="0 1.570796326795 0"/>
      <geometry><cylinder radius="0.0025" length="0.02"/></geometry>
    </collision>
  </link>
  <joint name="leg4_spin" type="revolute">
    <parent link="leg4_yoke"/>
    <child link="leg4_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.570796326795" upper="1.570796326795" effort="0" velocity="20"/>
  </joint>
  <link name="leg4_proximal">
    <inertial>
      <origin xyz="0.0392137561092 0 0" rpy="0 0 0"/>
      <mass value="0.018"/>
      <inertia ixx="4.1e-7" ixy="0" ixz="0" iyy="0.000009226311" iyz="0" izz="0.000009226311"/>
    </inertial>
    <visual name="leg4_proximal_cylinder">
      <origin xyz="0.0392137561092 0 0" rpy="0 1.570796326795 0"/>
      <geometry><cylinder radius="0.005" length="0.0784275122184"/></geometry>
      <material name="proximal"><color rgba="0.72 0.74 0.78 1"/></material>
    </visual>
    <visual name="leg4_proximal_end0">
      <origin xyz="0 0 0" rpy="0 1.570796326795 0"/>
      <geometry><sphere radius="0.005"/></geometry>
      <material name="proximal"><color rgba="0.72 0.74 0.78 1"/></material>
    </visual>
    <visual name="leg4_proximal_end1">
      <origin xyz="0.0784275122184 0 0" rpy="0 1.570796326795 0"/>
      <geometry><sphere radius="0.005"/></geometry>
      <material name="proximal"><color rgba="0.72 0.74 0.78 1"/></material>
    </visual>
    <collision name="leg4_proximal">
      <origin xyz="0.0392137561092 0 0" rpy="0 1.570796326795 0"/>
      <geometry><cylinder radius="0.005" length="0.0784275122184"/></geometry>
    </collision>
    <collision_checking><capsule name="leg4_proximal"/></collision_checking>
  </link>
  <joint name="leg4_elbow" type="revolute">
    <parent link="leg4_proximal"/>
    <child link="leg4_distal"/>
    <origin xyz="0.0784275122184 0 0" rpy="0 0 0"/>
    <axis xyz="0 -0.193833329145 0.981034474681"/>
    <limit lower="-1.303941559543" upper="1.314052318449" effort="0" velocity="20"/>
  </joint>
  <link name="leg4_distal">
    <inertial>
      <origin xyz="0.001297773314 0.251840544688 0.049758792836" rpy="0 0 0"/>
      <mass value="0.018"/>
      <inertia ixx="0.000658995961678" ixy="-0.000003267575389" ixz="-6.45609336e-7" iyy="0.000024920576795" iyz="-0.000125284288963" izz="0.000634259061527"/>
    </inertial>
    <visual name="leg4_distal_cylinder">
      <origin xyz="0.001297773314 0.251840544688 0.049758792836" rpy="-0.005055379453 -1.375728241793 -1.570796326795"/>
      <geometry><cylinder radius="0.004" length="0.513424898612"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <visual name="leg4_distal_end0">
      <origin xyz="0 0 0" rpy="-0.005055379453 -1.375728241793 -1.570796326795"/>
      <geometry><sphere radius="0.004"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <visual name="leg4_distal_end1">
      <origin xyz="0.002595546627 0.503681089375 0.099517585672" rpy="-0.005055379453 -1.375728241793 -1.570796326795"/>
      <geometry><sphere radius="0.004"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <collision name="leg4_distal">
      <origin xyz="0.001297773314 0.251840544688 0.049758792836" rpy="-0.005055379453 -1.375728241793 -1.570796326795"/>
      <geometry><cylinder radius="0.004" length="0.513424898612"/></geometry>
    </collision>
    <collision_checking><capsule name="leg4_distal"/></collision_checking>
  </link>
  <joint name="leg4_tip_fixed" type="fixed">
    <parent link="leg4_distal"/>
    <child link="leg4_tip"/>
    <origin xyz="0.002595546627 0.503681089375 0.099517585672" rpy="0 0 0"/>
  </joint>
  <link name="leg4_tip"/>
  <joint name="leg4_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg4_ball"/>
    <origin xyz="-0.0159503632957 0.0167462446717 0" rpy="0 0 0"/>
  </joint>
  <link name="leg4_ball"/>
  <!-- leg 5 -->
  <joint name="leg5_motor" type="revolute">
    <parent link="base"/>
    <child link="leg5_yoke"/>
    <origin xyz="-0.150440721658 -0.062308167678 0" rpy="2.022035880609 -0.2750695273 2.309908687728"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.907571211037" upper="1.570796326795" effort="2.5" velocity="20"/>
  </joint>
  <link name="leg5_yoke">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.004"/>
      <inertia ixx="2e-7" ixy="0" ixz="0" iyy="2e-7" iyz="0" izz="2e-7"/>
    </inertial>
    <visual name="yoke5_motor_pin">
      <origin xyz="0 0 0" rpy="0 0 -1.570796326795"/>
      <geometry><cylinder radius="0.0025" length="0.02"/></geometry>
      <material name="yoke"><color rgba="0.55 0.56 0.6 1"/></material>
    </visual>
    <visual name="yoke5_spin_pin">
      <origin xyz="0 0 0" rpy="0 1.570796326795 0"/>
      <geometry><cylinder radius="0.0025" length="0.02"/></geometry>
      <material name="yoke"><color rgba="0.55 0.56 0.6 1"/></material>
    </visual>
    <collision name="yoke5_motor_pin">
      <origin xyz="0 0 0" rpy="0 0 -1.570796326795"/>
      <geometry><cylinder radius="0.0025" length="0.02"/></geometry>
    </collision>
    <collision name="yoke5_spin_pin">
      <origin xyz="0 0 0" rpy="0 1.570796326795 0"/>
      <geometry><cylinder radius="0.0025" length="0.02"/></geometry>
    </collision>
  </link>
  <joint name="leg5_spin" type="revolute">
    <parent link="leg5_yoke"/>
    <child link="leg5_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.570796326795" upper="1.570796326795" effort="0" velocity="20"/>
  </joint>
  <link name="leg5_proximal">
    <inertial>
      <origin xyz="0.0392137561092 0 0" rpy="0 0 0"/>
      <mass value="0.018"/>
      <inertia ixx="4.1e-7" ixy="0" ixz="0" iyy="0.000009226311" iyz="0" izz="0.000009226311"/>
    </inertial>
    <visual name="leg5_proximal_cylinder">
      <origin xyz="0.0392137561092 0 0" rpy="0 1.570796326795 0"/>
      <geometry><cylinder radius="0.005" length="0.0784275122184"/></geometry>
      <material name="proximal"><color rgba="0.72 0.74 0.78 1"/></material>
    </visual>
    <visual name="leg5_proximal_end0">
      <origin xyz="0 0 0" rpy="0 1.570796326795 0"/>
      <geometry><sphere radius="0.005"/></geometry>
      <material name="proximal"><color rgba="0.72 0.74 0.78 1"/></material>
    </visual>
    <visual name="leg5_proximal_end1">
      <origin xyz="0.0784275122184 0 0" rpy="0 1.570796326795 0"/>
      <geometry><sphere radius="0.005"/></geometry>
      <material name="proximal"><color rgba="0.72 0.74 0.78 1"/></material>
    </visual>
    <collision name="leg5_proximal">
      <origin xyz="0.0392137561092 0 0" rpy="0 1.570796326795 0"/>
      <geometry><cylinder radius="0.005" length="0.0784275122184"/></geometry>
    </collision>
    <collision_checking><capsule name="leg5_proximal"/></collision_checking>
  </link>
  <joint name="leg5_elbow" type="revolute">
    <parent link="leg5_proximal"/>
    <child link="leg5_distal"/>
    <origin xyz="0.0784275122184 0 0" rpy="0 0 0"/>
    <axis xyz="0 0.193833329145 0.981034474681"/>
    <limit lower="-1.303941559543" upper="1.314052318449" effort="0" velocity="20"/>
  </joint>
  <link name="leg5_distal">
    <inertial>
      <origin xyz="0.001297773314 0.251840544688 -0.049758792836" rpy="0 0 0"/>
      <mass value="0.018"/>
      <inertia ixx="0.000658995961678" ixy="-0.000003267575389" ixz="6.45609336e-7" iyy="0.000024920576795" iyz="0.000125284288963" izz="0.000634259061527"/>
    </inertial>
    <visual name="leg5_distal_cylinder">
      <origin xyz="0.001297773314 0.251840544688 -0.049758792836" rpy="3.136537274137 -1.375728241793 1.570796326795"/>
      <geometry><cylinder radius="0.004" length="0.513424898612"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <visual name="leg5_distal_end0">
      <origin xyz="0 0 0" rpy="3.136537274137 -1.375728241793 1.570796326795"/>
      <geometry><sphere radius="0.004"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <visual name="leg5_distal_end1">
      <origin xyz="0.002595546627 0.503681089375 -0.099517585672" rpy="3.136537274137 -1.375728241793 1.570796326795"/>
      <geometry><sphere radius="0.004"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <collision name="leg5_distal">
      <origin xyz="0.001297773314 0.251840544688 -0.049758792836" rpy="3.136537274137 -1.375728241793 1.570796326795"/>
      <geometry><cylinder radius="0.004" length="0.513424898612"/></geometry>
    </collision>
    <collision_checking><capsule name="leg5_distal"/></collision_checking>
  </link>
  <joint name="leg5_tip_fixed" type="fixed">
    <parent link="leg5_distal"/>
    <child link="leg5_tip"/>
    <origin xyz="0.002595546627 0.503681089375 -0.099517585672" rpy="0 0 0"/>
  </joint>
  <link name="leg5_tip"/>
  <joint name="leg5_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg5_ball"/>
    <origin xyz="-0.0159503632957 -0.0167462446717 0" rpy="0 0 0"/>
  </joint>
  <link name="leg5_ball"/>
  <!-- leg 6 -->
  <joint name="leg6_motor" type="revolute">
    <parent link="base"/>
    <child link="leg6_yoke"/>
    <origin xyz="0.021259904757 -0.161439570559 0" rpy="1.119556772981 -0.2750695273 -0.215513585335"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.907571211037" upper="1.570796326795" effort="2.5" velocity="20"/>
  </joint>
  <link name="leg6_yoke">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.004"/>
      <inertia ixx="2e-7" ixy="0" ixz="0" iyy="2e-7" iyz="0" izz="2e-7"/>
    </inertial>
    <visual name="yoke6_motor_pin">
      <origin xyz="0 0 0" rpy="0 0 -1.570796326795"/>
      <geometry><cylinder radius="0.0025" length="0.02"/></geometry>
      <material name="yoke"><color rgba="0.55 0.56 0.6 1"/></material>
    </visual>
    <visual name="yoke6_spin_pin">
      <origin xyz="0 0 0" rpy="0 1.570796326795 0"/>
      <geometry><cylinder radius="0.0025" length="0.02"/></geometry>
      <material name="yoke"><color rgba="0.55 0.56 0.6 1"/></material>
    </visual>
    <collision name="yoke6_motor_pin">
      <origin xyz="0 0 0" rpy="0 0 -1.570796326795"/>
      <geometry><cylinder radius="0.0025" length="0.02"/></geometry>
    </collision>
    <collision name="yoke6_spin_pin">
      <origin xyz="0 0 0" rpy="0 1.570796326795 0"/>
      <geometry><cylinder radius="0.0025" length="0.02"/></geometry>
    </collision>
  </link>
  <joint name="leg6_spin" type="revolute">
    <parent link="leg6_yoke"/>
    <child link="leg6_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.570796326795" upper="1.570796326795" effort="0" velocity="20"/>
  </joint>
  <link name="leg6_proximal">
    <inertial>
      <origin xyz="0.0392137561092 0 0" rpy="0 0 0"/>
      <mass value="0.018"/>
      <inertia ixx="4.1e-7" ixy="0" ixz="0" iyy="0.000009226311" iyz="0" izz="0.000009226311"/>
    </inertial>
    <visual name="leg6_proximal_cylinder">
      <origin xyz="0.0392137561092 0 0" rpy="0 1.570796326795 0"/>
      <geometry><cylinder radius="0.005" length="0.0784275122184"/></geometry>
      <material name="proximal"><color rgba="0.72 0.74 0.78 1"/></material>
    </visual>
    <visual name="leg6_proximal_end0">
      <origin xyz="0 0 0" rpy="0 1.570796326795 0"/>
      <geometry><sphere radius="0.005"/></geometry>
      <material name="proximal"><color rgba="0.72 0.74 0.78 1"/></material>
    </visual>
    <visual name="leg6_proximal_end1">
      <origin xyz="0.0784275122184 0 0" rpy="0 1.570796326795 0"/>
      <geometry><sphere radius="0.005"/></geometry>
      <material name="proximal"><color rgba="0.72 0.74 0.78 1"/></material>
    </visual>
    <collision name="leg6_proximal">
      <origin xyz="0.0392137561092 0 0" rpy="0 1.570796326795 0"/>
      <geometry><cylinder radius="0.005" length="0.0784275122184"/></geometry>
    </collision>
    <collision_checking><capsule name="leg6_proximal"/></collision_checking>
  </link>
  <joint name="leg6_elbow" type="revolute">
    <parent link="leg6_proximal"/>
    <child link="leg6_distal"/>
    <origin xyz="0.0784275122184 0 0" rpy="0 0 0"/>
    <axis xyz="0 -0.193833329145 0.981034474681"/>
    <limit lower="-1.303941559543" upper="1.314052318449" effort="0" velocity="20"/>
  </joint>
  <link name="leg6_distal">
    <inertial>
      <origin xyz="0.001297773314 0.251840544688 0.049758792836" rpy="0 0 0"/>
      <mass value="0.018"/>
      <inertia ixx="0.000658995961678" ixy="-0.000003267575389" ixz="-6.45609336e-7" iyy="0.000024920576795" iyz="-0.000125284288963" izz="0.000634259061527"/>
    </inertial>
    <visual name="leg6_distal_cylinder">
      <origin xyz="0.001297773314 0.251840544688 0.049758792836" rpy="-0.005055379453 -1.375728241793 -1.570796326795"/>
      <geometry><cylinder radius="0.004" length="0.513424898612"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <visual name="leg6_distal_end0">
      <origin xyz="0 0 0" rpy="-0.005055379453 -1.375728241793 -1.570796326795"/>
      <geometry><sphere radius="0.004"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <visual name="leg6_distal_end1">
      <origin xyz="0.002595546627 0.503681089375 0.099517585672" rpy="-0.005055379453 -1.375728241793 -1.570796326795"/>
      <geometry><sphere radius="0.004"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <collision name="leg6_distal">
      <origin xyz="0.001297773314 0.251840544688 0.049758792836" rpy="-0.005055379453 -1.375728241793 -1.570796326795"/>
      <geometry><cylinder radius="0.004" length="0.513424898612"/></geometry>
    </collision>
    <collision_checking><capsule name="leg6_distal"/></collision_checking>
  </link>
  <joint name="leg6_tip_fixed" type="fixed">
    <parent link="leg6_distal"/>
    <child link="leg6_tip"/>
    <origin xyz="0.002595546627 0.503681089375 0.099517585672" rpy="0 0 0"/>
  </joint>
  <link name="leg6_tip"/>
  <joint name="leg6_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg6_ball"/>
    <origin xyz="-0.0065274916558 -0.0221865421495 0" rpy="0 0 0"/>
  </joint>
  <link name="leg6_ball"/>
</robot>
