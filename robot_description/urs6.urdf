<?xml version="1.0"?>
<!-- Generated from urs6.yaml by urs6_pin.urdf; do not edit: run `urs6 urdf` -->
<robot name="urs6">
  <link name="base">
    <visual name="motor1">
      <origin xyz="0.12918081690160499 -0.099131402880613798 0" rpy="2.0220358806091818 -0.27506952730044576 -1.878881517058405"/>
      <geometry><cylinder radius="0.044999999999999998" length="0.035000000000000003"/></geometry>
      <material name="motor"><color rgba="0.12 0.12 0.14000000000000001 1"/></material>
    </visual>
    <visual name="motor2">
      <origin xyz="0.12918081690160499 0.099131402880613798 0" rpy="1.1195567729806113 -0.2750695273004457 1.878881517058405"/>
      <geometry><cylinder radius="0.044999999999999998" length="0.035000000000000003"/></geometry>
      <material name="motor"><color rgba="0.12 0.12 0.14000000000000001 1"/></material>
    </visual>
    <visual name="motor3">
      <origin xyz="0.021259904756598998 0.16143957055872299 0" rpy="2.0220358806091818 -0.27506952730044493 0.21551358533479067"/>
      <geometry><cylinder radius="0.044999999999999998" length="0.035000000000000003"/></geometry>
      <material name="motor"><color rgba="0.12 0.12 0.14000000000000001 1"/></material>
    </visual>
    <visual name="motor4">
      <origin xyz="-0.15044072165820399 0.062308167678109101 0" rpy="1.1195567729806108 -0.27506952730044798 -2.3099086877279853"/>
      <geometry><cylinder radius="0.044999999999999998" length="0.035000000000000003"/></geometry>
      <material name="motor"><color rgba="0.12 0.12 0.14000000000000001 1"/></material>
    </visual>
    <visual name="motor5">
      <origin xyz="-0.15044072165820399 -0.062308167678108997 0" rpy="2.0220358806091823 -0.27506952730044826 2.3099086877279853"/>
      <geometry><cylinder radius="0.044999999999999998" length="0.035000000000000003"/></geometry>
      <material name="motor"><color rgba="0.12 0.12 0.14000000000000001 1"/></material>
    </visual>
    <visual name="motor6">
      <origin xyz="0.021259904756598998 -0.16143957055872299 0" rpy="1.1195567729806113 -0.27506952730044576 -0.21551358533479181"/>
      <geometry><cylinder radius="0.044999999999999998" length="0.035000000000000003"/></geometry>
      <material name="motor"><color rgba="0.12 0.12 0.14000000000000001 1"/></material>
    </visual>
    <visual name="base_plate">
      <origin xyz="0 0 -0.052189621272372783" rpy="0 0 0"/>
      <geometry><cylinder radius="0.21299999999999999" length="0.0080000000000000002"/></geometry>
      <material name="base"><color rgba="0.29999999999999999 0.29999999999999999 0.34999999999999998 1"/></material>
    </visual>
    <collision name="motor1">
      <origin xyz="0.12918081690160499 -0.099131402880613798 0" rpy="2.0220358806091818 -0.27506952730044576 -1.878881517058405"/>
      <geometry><cylinder radius="0.044999999999999998" length="0.035000000000000003"/></geometry>
    </collision>
    <collision name="motor2">
      <origin xyz="0.12918081690160499 0.099131402880613798 0" rpy="1.1195567729806113 -0.2750695273004457 1.878881517058405"/>
      <geometry><cylinder radius="0.044999999999999998" length="0.035000000000000003"/></geometry>
    </collision>
    <collision name="motor3">
      <origin xyz="0.021259904756598998 0.16143957055872299 0" rpy="2.0220358806091818 -0.27506952730044493 0.21551358533479067"/>
      <geometry><cylinder radius="0.044999999999999998" length="0.035000000000000003"/></geometry>
    </collision>
    <collision name="motor4">
      <origin xyz="-0.15044072165820399 0.062308167678109101 0" rpy="1.1195567729806108 -0.27506952730044798 -2.3099086877279853"/>
      <geometry><cylinder radius="0.044999999999999998" length="0.035000000000000003"/></geometry>
    </collision>
    <collision name="motor5">
      <origin xyz="-0.15044072165820399 -0.062308167678108997 0" rpy="2.0220358806091823 -0.27506952730044826 2.3099086877279853"/>
      <geometry><cylinder radius="0.044999999999999998" length="0.035000000000000003"/></geometry>
    </collision>
    <collision name="motor6">
      <origin xyz="0.021259904756598998 -0.16143957055872299 0" rpy="1.1195567729806113 -0.27506952730044576 -0.21551358533479181"/>
      <geometry><cylinder radius="0.044999999999999998" length="0.035000000000000003"/></geometry>
    </collision>
    <collision name="base_plate">
      <origin xyz="0 0 -0.052189621272372783" rpy="0 0 0"/>
      <geometry><cylinder radius="0.21299999999999999" length="0.0080000000000000002"/></geometry>
    </collision>
  </link>
  <joint name="platform_free" type="floating">
    <parent link="base"/>
    <child link="platform"/>
    <origin xyz="0 0 0.49999958039606801" rpy="0 0 0"/>
  </joint>
  <link name="platform">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.050000000000000003"/>
      <inertia ixx="1.4450000000000001e-05" ixy="0" ixz="0" iyy="1.4450000000000001e-05" iyz="0" izz="2.8900000000000001e-05"/>
    </inertial>
    <visual name="platform">
      <origin xyz="0 0 0.0030000000000000001" rpy="0 0 0"/>
      <geometry><cylinder radius="0.034000000000000002" length="0.0060000000000000001"/></geometry>
      <material name="platform"><color rgba="0.20000000000000001 0.41999999999999998 0.78000000000000003 1"/></material>
    </visual>
    <visual name="tool">
      <origin xyz="0 0 0.025000000000000001" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.050000000000000003"/></geometry>
      <material name="tool"><color rgba="0.92000000000000004 0.55000000000000004 0.10000000000000001 1"/></material>
    </visual>
    <visual name="marker_bracket">
      <origin xyz="-0.050500000000000003 2.3524306046253317e-19 0.0080000000000000002" rpy="0 0 3.1415926535897931"/>
      <geometry><box size="0.045000000000000005 0.02 0.0040000000000000001"/></geometry>
      <material name="bracket"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="marker_plate">
      <origin xyz="-0.071499999999999994 3.3306690738754697e-19 0.045999999999999999" rpy="1.5707963267948963 0 -1.5707963267948963"/>
      <geometry><box size="0.071999999999999995 0.071999999999999995 0.0030000000000000001"/></geometry>
      <material name="marker"><color rgba="1 1 1 1"/></material>
    </visual>
    <collision name="platform">
      <origin xyz="0 0 0.0030000000000000001" rpy="0 0 0"/>
      <geometry><cylinder radius="0.034000000000000002" length="0.0060000000000000001"/></geometry>
    </collision>
    <collision name="tool">
      <origin xyz="0 0 0.025000000000000001" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.050000000000000003"/></geometry>
    </collision>
    <collision name="marker_bracket">
      <origin xyz="-0.050500000000000003 2.3524306046253317e-19 0.0080000000000000002" rpy="0 0 3.1415926535897931"/>
      <geometry><box size="0.045000000000000005 0.02 0.0040000000000000001"/></geometry>
    </collision>
    <collision name="marker_plate">
      <origin xyz="-0.071499999999999994 3.3306690738754697e-19 0.045999999999999999" rpy="1.5707963267948963 0 -1.5707963267948963"/>
      <geometry><box size="0.071999999999999995 0.071999999999999995 0.0030000000000000001"/></geometry>
    </collision>
  </link>
  <!-- leg 1 -->
  <joint name="leg1_motor" type="revolute">
    <parent link="base"/>
    <child link="leg1_yoke"/>
    <origin xyz="0.12918081690160499 -0.099131402880613798 0" rpy="2.0220358806091818 -0.27506952730044576 -1.878881517058405"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="2.5" velocity="20.0"/>
  </joint>
  <link name="leg1_yoke">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0040000000000000001"/>
      <inertia ixx="1.9999999999999999e-07" ixy="0" ixz="0" iyy="1.9999999999999999e-07" iyz="0" izz="1.9999999999999999e-07"/>
    </inertial>
  </link>
  <joint name="leg1_spin" type="revolute">
    <parent link="leg1_yoke"/>
    <child link="leg1_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 -2.7998380878462285e-17 7.1063009973976569e-16"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg1_proximal">
    <inertial>
      <origin xyz="0.039213756109199041 -1.0979216792204821e-18 2.786647541505096e-17" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="4.0999999999999999e-07" ixy="2.4684243332097672e-22" ixz="-6.2651359652667933e-21" iyy="9.2263110000000002e-06" iyz="1.7541366301089216e-37" izz="9.2263110000000002e-06"/>
    </inertial>
    <visual name="leg1_proximal_cylinder">
      <origin xyz="0.039213756109199041 -1.0979216792204821e-18 2.786647541505096e-17" rpy="2.7998380878462285e-17 1.5707963267948959 0"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.078427512218398082"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="leg1_proximal_end0">
      <origin xyz="0 0 0" rpy="2.7998380878462285e-17 1.5707963267948959 0"/>
      <geometry><sphere radius="0.0050000000000000001"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="leg1_proximal_end1">
      <origin xyz="0.078427512218398082 -2.1958433584409642e-18 5.5732950830101919e-17" rpy="2.7998380878462285e-17 1.5707963267948959 0"/>
      <geometry><sphere radius="0.0050000000000000001"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <collision name="leg1_proximal">
      <origin xyz="0.039213756109199041 -1.0979216792204821e-18 2.786647541505096e-17" rpy="2.7998380878462285e-17 1.5707963267948959 0"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.078427512218398082"/></geometry>
    </collision>
    <collision_checking><capsule name="leg1_proximal"/></collision_checking>
  </link>
  <joint name="leg1_elbow" type="revolute">
    <parent link="leg1_proximal"/>
    <child link="leg1_distal"/>
    <origin xyz="0.078427512218398082 -2.1958433584409642e-18 5.5732950830101919e-17" rpy="0 0 0"/>
    <axis xyz="-6.9172560721429342e-16 0.19383332914530091 0.98103447468091021"/>
    <limit lower="-1.3039415595427897" upper="1.3140523184487043" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg1_distal">
    <inertial>
      <origin xyz="0.0012977733136870142 0.25184054468754846 -0.049758792835930633" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="0.00065899596167817557" ixy="-3.2675753886767301e-06" ixz="6.4560933602916302e-07" iyy="2.4920576794956123e-05" iyz="0.00012528428896339838" izz="0.00063425906152686821"/>
    </inertial>
    <visual name="leg1_distal_cylinder">
      <origin xyz="0.0012977733136870142 0.25184054468754846 -0.049758792835930633" rpy="3.1365372741368356 -1.3757282417934102 1.5707963267948966"/>
      <geometry><cylinder radius="0.0040000000000000001" length="0.51342489861160368"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <visual name="leg1_distal_end0">
      <origin xyz="0 0 0" rpy="3.1365372741368356 -1.3757282417934102 1.5707963267948966"/>
      <geometry><sphere radius="0.0040000000000000001"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <visual name="leg1_distal_end1">
      <origin xyz="0.0025955466273740284 0.50368108937509692 -0.099517585671861267" rpy="3.1365372741368356 -1.3757282417934102 1.5707963267948966"/>
      <geometry><sphere radius="0.0040000000000000001"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <collision name="leg1_distal">
      <origin xyz="0.0012977733136870142 0.25184054468754846 -0.049758792835930633" rpy="3.1365372741368356 -1.3757282417934102 1.5707963267948966"/>
      <geometry><cylinder radius="0.0040000000000000001" length="0.51342489861160368"/></geometry>
    </collision>
    <collision_checking><capsule name="leg1_distal"/></collision_checking>
  </link>
  <joint name="leg1_tip_fixed" type="fixed">
    <parent link="leg1_distal"/>
    <child link="leg1_tip"/>
    <origin xyz="0.0025955466273740284 0.50368108937509692 -0.099517585671861267" rpy="0 0 0"/>
  </joint>
  <link name="leg1_tip"/>
  <joint name="leg1_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg1_ball"/>
    <origin xyz="0.022477854951520101 -0.0054402974778021704 0" rpy="0 0 0"/>
  </joint>
  <link name="leg1_ball"/>
  <!-- leg 2 -->
  <joint name="leg2_motor" type="revolute">
    <parent link="base"/>
    <child link="leg2_yoke"/>
    <origin xyz="0.12918081690160499 0.099131402880613798 0" rpy="1.1195567729806113 -0.2750695273004457 1.878881517058405"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="2.5" velocity="20.0"/>
  </joint>
  <link name="leg2_yoke">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0040000000000000001"/>
      <inertia ixx="1.9999999999999999e-07" ixy="0" ixz="0" iyy="1.9999999999999999e-07" iyz="0" izz="1.9999999999999999e-07"/>
    </inertial>
  </link>
  <joint name="leg2_spin" type="revolute">
    <parent link="leg2_yoke"/>
    <child link="leg2_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 -2.7998380878462285e-17 -7.1063009973976569e-16"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg2_proximal">
    <inertial>
      <origin xyz="0.039213756109199041 -1.0979216792204821e-18 -2.786647541505096e-17" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="4.0999999999999999e-07" ixy="2.4684243332097672e-22" ixz="6.2651359652667933e-21" iyy="9.2263110000000002e-06" iyz="-1.7541366301089216e-37" izz="9.2263110000000002e-06"/>
    </inertial>
    <visual name="leg2_proximal_cylinder">
      <origin xyz="0.039213756109199041 -1.0979216792204821e-18 -2.786647541505096e-17" rpy="3.1415926535897931 1.5707963267948959 3.1415926535897931"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.078427512218398082"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="leg2_proximal_end0">
      <origin xyz="0 0 0" rpy="3.1415926535897931 1.5707963267948959 3.1415926535897931"/>
      <geometry><sphere radius="0.0050000000000000001"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="leg2_proximal_end1">
      <origin xyz="0.078427512218398082 -2.1958433584409642e-18 -5.5732950830101919e-17" rpy="3.1415926535897931 1.5707963267948959 3.1415926535897931"/>
      <geometry><sphere radius="0.0050000000000000001"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <collision name="leg2_proximal">
      <origin xyz="0.039213756109199041 -1.0979216792204821e-18 -2.786647541505096e-17" rpy="3.1415926535897931 1.5707963267948959 3.1415926535897931"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.078427512218398082"/></geometry>
    </collision>
    <collision_checking><capsule name="leg2_proximal"/></collision_checking>
  </link>
  <joint name="leg2_elbow" type="revolute">
    <parent link="leg2_proximal"/>
    <child link="leg2_distal"/>
    <origin xyz="0.078427512218398082 -2.1958433584409642e-18 -5.5732950830101919e-17" rpy="0 0 0"/>
    <axis xyz="6.9172560721429342e-16 -0.19383332914530091 0.98103447468091021"/>
    <limit lower="-1.3039415595427897" upper="1.3140523184487043" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg2_distal">
    <inertial>
      <origin xyz="0.0012977733136870142 0.25184054468754846 0.049758792835930633" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="0.00065899596167817557" ixy="-3.2675753886767301e-06" ixz="-6.4560933602916302e-07" iyy="2.4920576794956123e-05" iyz="-0.00012528428896339838" izz="0.00063425906152686821"/>
    </inertial>
    <visual name="leg2_distal_cylinder">
      <origin xyz="0.0012977733136870142 0.25184054468754846 0.049758792835930633" rpy="-0.0050553794529575313 -1.3757282417934098 -1.5707963267948966"/>
      <geometry><cylinder radius="0.0040000000000000001" length="0.51342489861160368"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <visual name="leg2_distal_end0">
      <origin xyz="0 0 0" rpy="-0.0050553794529575313 -1.3757282417934098 -1.5707963267948966"/>
      <geometry><sphere radius="0.0040000000000000001"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <visual name="leg2_distal_end1">
      <origin xyz="0.0025955466273740284 0.50368108937509692 0.099517585671861267" rpy="-0.0050553794529575313 -1.3757282417934098 -1.5707963267948966"/>
      <geometry><sphere radius="0.0040000000000000001"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <collision name="leg2_distal">
      <origin xyz="0.0012977733136870142 0.25184054468754846 0.049758792835930633" rpy="-0.0050553794529575313 -1.3757282417934098 -1.5707963267948966"/>
      <geometry><cylinder radius="0.0040000000000000001" length="0.51342489861160368"/></geometry>
    </collision>
    <collision_checking><capsule name="leg2_distal"/></collision_checking>
  </link>
  <joint name="leg2_tip_fixed" type="fixed">
    <parent link="leg2_distal"/>
    <child link="leg2_tip"/>
    <origin xyz="0.0025955466273740284 0.50368108937509692 0.099517585671861267" rpy="0 0 0"/>
  </joint>
  <link name="leg2_tip"/>
  <joint name="leg2_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg2_ball"/>
    <origin xyz="0.022477854951520101 0.0054402974778021704 0" rpy="0 0 0"/>
  </joint>
  <link name="leg2_ball"/>
  <!-- leg 3 -->
  <joint name="leg3_motor" type="revolute">
    <parent link="base"/>
    <child link="leg3_yoke"/>
    <origin xyz="0.021259904756598998 0.16143957055872299 0" rpy="2.0220358806091818 -0.27506952730044493 0.21551358533479067"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="2.5" velocity="20.0"/>
  </joint>
  <link name="leg3_yoke">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0040000000000000001"/>
      <inertia ixx="1.9999999999999999e-07" ixy="0" ixz="0" iyy="1.9999999999999999e-07" iyz="0" izz="1.9999999999999999e-07"/>
    </inertial>
  </link>
  <joint name="leg3_spin" type="revolute">
    <parent link="leg3_yoke"/>
    <child link="leg3_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 -3.810014484299785e-17 -1.9878650849579784e-15"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg3_proximal">
    <inertial>
      <origin xyz="0.039213756109198979 -1.4940497875984728e-18 -7.7951656619534273e-17" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="4.0999999999999999e-07" ixy="3.3590272608091525e-22" ixz="1.752563681503096e-20" iyy="9.2263110000000002e-06" iyz="-6.6772930111845503e-37" izz="9.2263110000000002e-06"/>
    </inertial>
    <visual name="leg3_proximal_cylinder">
      <origin xyz="0.039213756109198979 -1.4940497875984728e-18 -7.7951656619534273e-17" rpy="3.1415926535897931 1.5707963267948946 3.1415926535897931"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.078427512218397957"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="leg3_proximal_end0">
      <origin xyz="0 0 0" rpy="3.1415926535897931 1.5707963267948946 3.1415926535897931"/>
      <geometry><sphere radius="0.0050000000000000001"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="leg3_proximal_end1">
      <origin xyz="0.078427512218397957 -2.9880995751969457e-18 -1.5590331323906855e-16" rpy="3.1415926535897931 1.5707963267948946 3.1415926535897931"/>
      <geometry><sphere radius="0.0050000000000000001"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <collision name="leg3_proximal">
      <origin xyz="0.039213756109198979 -1.4940497875984728e-18 -7.7951656619534273e-17" rpy="3.1415926535897931 1.5707963267948946 3.1415926535897931"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.078427512218397957"/></geometry>
    </collision>
    <collision_checking><capsule name="leg3_proximal"/></collision_checking>
  </link>
  <joint name="leg3_elbow" type="revolute">
    <parent link="leg3_proximal"/>
    <child link="leg3_distal"/>
    <origin xyz="0.078427512218397957 -2.9880995751969457e-18 -1.5590331323906855e-16" rpy="0 0 0"/>
    <axis xyz="1.9575492572741098e-15 0.19383332914530038 0.98103447468091032"/>
    <limit lower="-1.3039415595427897" upper="1.3140523184487043" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg3_distal">
    <inertial>
      <origin xyz="0.0012977733136868548 0.25184054468754863 -0.049758792835930522" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="0.00065899596167817557" ixy="-3.2675753886763269e-06" ixz="6.456093360290815e-07" iyy="2.4920576794956123e-05" iyz="0.000125284288963398" izz="0.00063425906152686843"/>
    </inertial>
    <visual name="leg3_distal_cylinder">
      <origin xyz="0.0012977733136868548 0.25184054468754863 -0.049758792835930522" rpy="3.1365372741368365 -1.3757282417934107 1.5707963267948966"/>
      <geometry><cylinder radius="0.0040000000000000001" length="0.51342489861160401"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <visual name="leg3_distal_end0">
      <origin xyz="0 0 0" rpy="3.1365372741368365 -1.3757282417934107 1.5707963267948966"/>
      <geometry><sphere radius="0.0040000000000000001"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <visual name="leg3_distal_end1">
      <origin xyz="0.0025955466273737096 0.50368108937509726 -0.099517585671861045" rpy="3.1365372741368365 -1.3757282417934107 1.5707963267948966"/>
      <geometry><sphere radius="0.0040000000000000001"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <collision name="leg3_distal">
      <origin xyz="0.0012977733136868548 0.25184054468754863 -0.049758792835930522" rpy="3.1365372741368365 -1.3757282417934107 1.5707963267948966"/>
      <geometry><cylinder radius="0.0040000000000000001" length="0.51342489861160401"/></geometry>
    </collision>
    <collision_checking><capsule name="leg3_distal"/></collision_checking>
  </link>
  <joint name="leg3_tip_fixed" type="fixed">
    <parent link="leg3_distal"/>
    <child link="leg3_tip"/>
    <origin xyz="0.0025955466273737096 0.50368108937509726 -0.099517585671861045" rpy="0 0 0"/>
  </joint>
  <link name="leg3_tip"/>
  <joint name="leg3_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg3_ball"/>
    <origin xyz="-0.0065274916558389698 0.022186542149499399 0" rpy="0 0 0"/>
  </joint>
  <link name="leg3_ball"/>
  <!-- leg 4 -->
  <joint name="leg4_motor" type="revolute">
    <parent link="base"/>
    <child link="leg4_yoke"/>
    <origin xyz="-0.15044072165820399 0.062308167678109101 0" rpy="1.1195567729806108 -0.27506952730044798 -2.3099086877279853"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="2.5" velocity="20.0"/>
  </joint>
  <link name="leg4_yoke">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0040000000000000001"/>
      <inertia ixx="1.9999999999999999e-07" ixy="0" ixz="0" iyy="1.9999999999999999e-07" iyz="0" izz="1.9999999999999999e-07"/>
    </inertial>
  </link>
  <joint name="leg4_spin" type="revolute">
    <parent link="leg4_yoke"/>
    <child link="leg4_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 -1.5906283473206177e-17 -2.1041153180673014e-15"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg4_proximal">
    <inertial>
      <origin xyz="0.039213756109198784 -6.2374512072208639e-19 -8.2510264908320383e-17" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="4.0999999999999999e-07" ixy="1.4023474195394581e-22" ixz="1.8550535023945251e-20" iyy="9.2263110000000002e-06" iyz="-2.950700686705127e-37" izz="9.2263110000000002e-06"/>
    </inertial>
    <visual name="leg4_proximal_cylinder">
      <origin xyz="0.039213756109198784 -6.2374512072208639e-19 -8.2510264908320383e-17" rpy="3.1415926535897931 1.5707963267948946 3.1415926535897931"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.078427512218397569"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="leg4_proximal_end0">
      <origin xyz="0 0 0" rpy="3.1415926535897931 1.5707963267948946 3.1415926535897931"/>
      <geometry><sphere radius="0.0050000000000000001"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="leg4_proximal_end1">
      <origin xyz="0.078427512218397569 -1.2474902414441728e-18 -1.6502052981664077e-16" rpy="3.1415926535897931 1.5707963267948946 3.1415926535897931"/>
      <geometry><sphere radius="0.0050000000000000001"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <collision name="leg4_proximal">
      <origin xyz="0.039213756109198784 -6.2374512072208639e-19 -8.2510264908320383e-17" rpy="3.1415926535897931 1.5707963267948946 3.1415926535897931"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.078427512218397569"/></geometry>
    </collision>
    <collision_checking><capsule name="leg4_proximal"/></collision_checking>
  </link>
  <joint name="leg4_elbow" type="revolute">
    <parent link="leg4_proximal"/>
    <child link="leg4_distal"/>
    <origin xyz="0.078427512218397569 -1.2474902414441728e-18 -1.6502052981664077e-16" rpy="0 0 0"/>
    <axis xyz="2.0611264978482709e-15 -0.19383332914530124 0.9810344746809101"/>
    <limit lower="-1.3039415595427866" upper="1.3140523184487074" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg4_distal">
    <inertial>
      <origin xyz="0.001297773313687877 0.25184054468754841 0.049758792835930717" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="0.00065899596167817557" ixy="-3.2675753886789036e-06" ixz="-6.4560933602959363e-07" iyy="2.4920576794956123e-05" iyz="-0.00012528428896339859" izz="0.00063425906152686821"/>
    </inertial>
    <visual name="leg4_distal_cylinder">
      <origin xyz="0.001297773313687877 0.25184054468754841 0.049758792835930717" rpy="-0.00505537945296064 -1.3757282417934098 -1.5707963267948966"/>
      <geometry><cylinder radius="0.0040000000000000001" length="0.51342489861160356"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <visual name="leg4_distal_end0">
      <origin xyz="0 0 0" rpy="-0.00505537945296064 -1.3757282417934098 -1.5707963267948966"/>
      <geometry><sphere radius="0.0040000000000000001"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <visual name="leg4_distal_end1">
      <origin xyz="0.002595546627375754 0.50368108937509681 0.099517585671861433" rpy="-0.00505537945296064 -1.3757282417934098 -1.5707963267948966"/>
      <geometry><sphere radius="0.0040000000000000001"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <collision name="leg4_distal">
      <origin xyz="0.001297773313687877 0.25184054468754841 0.049758792835930717" rpy="-0.00505537945296064 -1.3757282417934098 -1.5707963267948966"/>
      <geometry><cylinder radius="0.0040000000000000001" length="0.51342489861160356"/></geometry>
    </collision>
    <collision_checking><capsule name="leg4_distal"/></collision_checking>
  </link>
  <joint name="leg4_tip_fixed" type="fixed">
    <parent link="leg4_distal"/>
    <child link="leg4_tip"/>
    <origin xyz="0.002595546627375754 0.50368108937509681 0.099517585671861433" rpy="0 0 0"/>
  </joint>
  <link name="leg4_tip"/>
  <joint name="leg4_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg4_ball"/>
    <origin xyz="-0.0159503632956812 0.016746244671697198 0" rpy="0 0 0"/>
  </joint>
  <link name="leg4_ball"/>
  <!-- leg 5 -->
  <joint name="leg5_motor" type="revolute">
    <parent link="base"/>
    <child link="leg5_yoke"/>
    <origin xyz="-0.15044072165820399 -0.062308167678108997 0" rpy="2.0220358806091823 -0.27506952730044826 2.3099086877279853"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="2.5" velocity="20.0"/>
  </joint>
  <link name="leg5_yoke">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0040000000000000001"/>
      <inertia ixx="1.9999999999999999e-07" ixy="0" ixz="0" iyy="1.9999999999999999e-07" iyz="0" izz="1.9999999999999999e-07"/>
    </inertial>
  </link>
  <joint name="leg5_spin" type="revolute">
    <parent link="leg5_yoke"/>
    <child link="leg5_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 7.2568968484097313e-17 3.2100559675335935e-15"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg5_proximal">
    <inertial>
      <origin xyz="0.039213756109198819 2.8457018312315278e-18 1.2587835180774057e-16" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="4.0999999999999999e-07" ixy="-6.3979059510500046e-22" ixz="-2.8300851737182063e-20" iyy="9.2263110000000002e-06" iyz="-2.0537636177886759e-36" izz="9.2263110000000002e-06"/>
    </inertial>
    <visual name="leg5_proximal_cylinder">
      <origin xyz="0.039213756109198819 2.8457018312315278e-18 1.2587835180774057e-16" rpy="-7.2568968484097313e-17 1.5707963267948934 0"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.078427512218397638"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="leg5_proximal_end0">
      <origin xyz="0 3.8518598887744717e-34 0" rpy="-7.2568968484097313e-17 1.5707963267948934 0"/>
      <geometry><sphere radius="0.0050000000000000001"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="leg5_proximal_end1">
      <origin xyz="0.078427512218397638 5.6914036624630556e-18 2.5175670361548115e-16" rpy="-7.2568968484097313e-17 1.5707963267948934 0"/>
      <geometry><sphere radius="0.0050000000000000001"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <collision name="leg5_proximal">
      <origin xyz="0.039213756109198819 2.8457018312315278e-18 1.2587835180774057e-16" rpy="-7.2568968484097313e-17 1.5707963267948934 0"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.078427512218397638"/></geometry>
    </collision>
    <collision_checking><capsule name="leg5_proximal"/></collision_checking>
  </link>
  <joint name="leg5_elbow" type="revolute">
    <parent link="leg5_proximal"/>
    <child link="leg5_distal"/>
    <origin xyz="0.078427512218397638 5.6914036624630556e-18 2.5175670361548115e-16" rpy="0 0 0"/>
    <axis xyz="-3.1632418545595523e-15 0.1938333291453016 0.98103447468090998"/>
    <limit lower="-1.303941559542787" upper="1.314052318448707" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg5_distal">
    <inertial>
      <origin xyz="0.0012977733136878341 0.25184054468754841 -0.0497587928359308" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="0.00065899596167817557" ixy="-3.2675753886787939e-06" ixz="6.4560933602957309e-07" iyy="2.4920576794956343e-05" iyz="0.00012528428896339878" izz="0.0006342590615268681"/>
    </inertial>
    <visual name="leg5_distal_cylinder">
      <origin xyz="0.0012977733136878341 0.25184054468754841 -0.0497587928359308" rpy="3.1365372741368325 -1.3757282417934096 1.5707963267948966"/>
      <geometry><cylinder radius="0.0040000000000000001" length="0.51342489861160368"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <visual name="leg5_distal_end0">
      <origin xyz="0 0 0" rpy="3.1365372741368325 -1.3757282417934096 1.5707963267948966"/>
      <geometry><sphere radius="0.0040000000000000001"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <visual name="leg5_distal_end1">
      <origin xyz="0.0025955466273756681 0.50368108937509681 -0.0995175856718616" rpy="3.1365372741368325 -1.3757282417934096 1.5707963267948966"/>
      <geometry><sphere radius="0.0040000000000000001"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <collision name="leg5_distal">
      <origin xyz="0.0012977733136878341 0.25184054468754841 -0.0497587928359308" rpy="3.1365372741368325 -1.3757282417934096 1.5707963267948966"/>
      <geometry><cylinder radius="0.0040000000000000001" length="0.51342489861160368"/></geometry>
    </collision>
    <collision_checking><capsule name="leg5_distal"/></collision_checking>
  </link>
  <joint name="leg5_tip_fixed" type="fixed">
    <parent link="leg5_distal"/>
    <child link="leg5_tip"/>
    <origin xyz="0.0025955466273756681 0.50368108937509681 -0.0995175856718616" rpy="0 0 0"/>
  </joint>
  <link name="leg5_tip"/>
  <joint name="leg5_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg5_ball"/>
    <origin xyz="-0.0159503632956812 -0.016746244671697198 0" rpy="0 0 0"/>
  </joint>
  <link name="leg5_ball"/>
  <!-- leg 6 -->
  <joint name="leg6_motor" type="revolute">
    <parent link="base"/>
    <child link="leg6_yoke"/>
    <origin xyz="0.021259904756598998 -0.16143957055872299 0" rpy="1.1195567729806113 -0.27506952730044576 -0.21551358533479181"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="2.5" velocity="20.0"/>
  </joint>
  <link name="leg6_yoke">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0040000000000000001"/>
      <inertia ixx="1.9999999999999999e-07" ixy="0" ixz="0" iyy="1.9999999999999999e-07" iyz="0" izz="1.9999999999999999e-07"/>
    </inertial>
  </link>
  <joint name="leg6_spin" type="revolute">
    <parent link="leg6_yoke"/>
    <child link="leg6_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 1.6648081349156579e-19 1.2358254433209037e-15"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg6_proximal">
    <inertial>
      <origin xyz="0.039213756109198923 6.5283380171192948e-21 4.8461357527928553e-17" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="4.0999999999999999e-07" ixy="-1.4677466272746399e-24" ixz="-1.089542145002996e-20" iyy="9.2263110000000002e-06" iyz="-1.8138786263344432e-39" izz="9.2263110000000002e-06"/>
    </inertial>
    <visual name="leg6_proximal_cylinder">
      <origin xyz="0.039213756109198923 6.5283380171192948e-21 4.8461357527928553e-17" rpy="-1.6648081349156579e-19 1.5707963267948954 0"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.078427512218397846"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="leg6_proximal_end0">
      <origin xyz="0 0 0" rpy="-1.6648081349156579e-19 1.5707963267948954 0"/>
      <geometry><sphere radius="0.0050000000000000001"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="leg6_proximal_end1">
      <origin xyz="0.078427512218397846 1.305667603423859e-20 9.6922715055857105e-17" rpy="-1.6648081349156579e-19 1.5707963267948954 0"/>
      <geometry><sphere radius="0.0050000000000000001"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <collision name="leg6_proximal">
      <origin xyz="0.039213756109198923 6.5283380171192948e-21 4.8461357527928553e-17" rpy="-1.6648081349156579e-19 1.5707963267948954 0"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.078427512218397846"/></geometry>
    </collision>
    <collision_checking><capsule name="leg6_proximal"/></collision_checking>
  </link>
  <joint name="leg6_elbow" type="revolute">
    <parent link="leg6_proximal"/>
    <child link="leg6_distal"/>
    <origin xyz="0.078427512218397846 1.305667603423859e-20 9.6922715055857105e-17" rpy="0 0 0"/>
    <axis xyz="-1.2123550950553076e-15 -0.19383332914530105 0.9810344746809101"/>
    <limit lower="-1.3039415595427895" upper="1.3140523184487045" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg6_distal">
    <inertial>
      <origin xyz="0.001297773313687001 0.25184054468754835 0.049758792835930647" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="0.00065899596167817557" ixy="-3.2675753886766984e-06" ixz="-6.456093360291572e-07" iyy="2.4920576794956268e-05" iyz="-0.00012528428896339846" izz="0.00063425906152686821"/>
    </inertial>
    <visual name="leg6_distal_cylinder">
      <origin xyz="0.001297773313687001 0.25184054468754835 0.049758792835930647" rpy="-0.0050553794529570872 -1.3757282417934098 -1.5707963267948966"/>
      <geometry><cylinder radius="0.0040000000000000001" length="0.51342489861160345"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <visual name="leg6_distal_end0">
      <origin xyz="0 0 0" rpy="-0.0050553794529570872 -1.3757282417934098 -1.5707963267948966"/>
      <geometry><sphere radius="0.0040000000000000001"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <visual name="leg6_distal_end1">
      <origin xyz="0.0025955466273740019 0.5036810893750967 0.099517585671861294" rpy="-0.0050553794529570872 -1.3757282417934098 -1.5707963267948966"/>
      <geometry><sphere radius="0.0040000000000000001"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <collision name="leg6_distal">
      <origin xyz="0.001297773313687001 0.25184054468754835 0.049758792835930647" rpy="-0.0050553794529570872 -1.3757282417934098 -1.5707963267948966"/>
      <geometry><cylinder radius="0.0040000000000000001" length="0.51342489861160345"/></geometry>
    </collision>
    <collision_checking><capsule name="leg6_distal"/></collision_checking>
  </link>
  <joint name="leg6_tip_fixed" type="fixed">
    <parent link="leg6_distal"/>
    <child link="leg6_tip"/>
    <origin xyz="0.0025955466273740019 0.5036810893750967 0.099517585671861294" rpy="0 0 0"/>
  </joint>
  <link name="leg6_tip"/>
  <joint name="leg6_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg6_ball"/>
    <origin xyz="-0.0065274916558389897 -0.022186542149499399 0" rpy="0 0 0"/>
  </joint>
  <link name="leg6_ball"/>
</robot>
