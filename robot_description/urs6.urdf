<?xml version="1.0"?>
<!-- Generated from urs6.yaml by urs6_pin.urdf; do not edit: run `urs6 urdf` -->
<robot name="urs6">
  <link name="base">
    <visual name="motor1">
      <origin xyz="0.156553450592571 -0.067757714076421394 0" rpy="1.0707493992056603 -0.23308784096393195 0.95933146594382834"/>
      <geometry><cylinder radius="0.044999999999999998" length="0.035000000000000003"/></geometry>
      <material name="motor"><color rgba="0.12 0.12 0.14000000000000001 1"/></material>
    </visual>
    <visual name="motor2">
      <origin xyz="0.156553450592571 0.067757714076421394 0" rpy="2.0708432543841329 -0.23308784096393165 -0.95933146594382812"/>
      <geometry><cylinder radius="0.044999999999999998" length="0.035000000000000003"/></geometry>
      <material name="motor"><color rgba="0.12 0.12 0.14000000000000001 1"/></material>
    </visual>
    <visual name="motor3">
      <origin xyz="-0.019596823603742 0.16945812230148899 0" rpy="1.0707493992056596 -0.23308784096393553 3.0537265683370252"/>
      <geometry><cylinder radius="0.044999999999999998" length="0.035000000000000003"/></geometry>
      <material name="motor"><color rgba="0.12 0.12 0.14000000000000001 1"/></material>
    </visual>
    <visual name="motor4">
      <origin xyz="-0.13695662698882899 0.101700408225068 0" rpy="2.0708432543841333 -0.23308784096393276 1.135063636449366"/>
      <geometry><cylinder radius="0.044999999999999998" length="0.035000000000000003"/></geometry>
      <material name="motor"><color rgba="0.12 0.12 0.14000000000000001 1"/></material>
    </visual>
    <visual name="motor5">
      <origin xyz="-0.13695662698882899 -0.101700408225067 0" rpy="1.0707493992056603 -0.23308784096392854 -1.1350636364493694"/>
      <geometry><cylinder radius="0.044999999999999998" length="0.035000000000000003"/></geometry>
      <material name="motor"><color rgba="0.12 0.12 0.14000000000000001 1"/></material>
    </visual>
    <visual name="motor6">
      <origin xyz="-0.019596823603742 -0.16945812230148899 0" rpy="2.0708432543841333 -0.23308784096393476 -3.053726568337026"/>
      <geometry><cylinder radius="0.044999999999999998" length="0.035000000000000003"/></geometry>
      <material name="motor"><color rgba="0.12 0.12 0.14000000000000001 1"/></material>
    </visual>
    <visual name="base_plate">
      <origin xyz="0 0 -0.051967198407125978" rpy="0 0 0"/>
      <geometry><cylinder radius="0.221" length="0.0080000000000000002"/></geometry>
      <material name="base"><color rgba="0.29999999999999999 0.29999999999999999 0.34999999999999998 1"/></material>
    </visual>
    <collision name="motor1">
      <origin xyz="0.156553450592571 -0.067757714076421394 0" rpy="1.0707493992056603 -0.23308784096393195 0.95933146594382834"/>
      <geometry><cylinder radius="0.044999999999999998" length="0.035000000000000003"/></geometry>
    </collision>
    <collision name="motor2">
      <origin xyz="0.156553450592571 0.067757714076421394 0" rpy="2.0708432543841329 -0.23308784096393165 -0.95933146594382812"/>
      <geometry><cylinder radius="0.044999999999999998" length="0.035000000000000003"/></geometry>
    </collision>
    <collision name="motor3">
      <origin xyz="-0.019596823603742 0.16945812230148899 0" rpy="1.0707493992056596 -0.23308784096393553 3.0537265683370252"/>
      <geometry><cylinder radius="0.044999999999999998" length="0.035000000000000003"/></geometry>
    </collision>
    <collision name="motor4">
      <origin xyz="-0.13695662698882899 0.101700408225068 0" rpy="2.0708432543841333 -0.23308784096393276 1.135063636449366"/>
      <geometry><cylinder radius="0.044999999999999998" length="0.035000000000000003"/></geometry>
    </collision>
    <collision name="motor5">
      <origin xyz="-0.13695662698882899 -0.101700408225067 0" rpy="1.0707493992056603 -0.23308784096392854 -1.1350636364493694"/>
      <geometry><cylinder radius="0.044999999999999998" length="0.035000000000000003"/></geometry>
    </collision>
    <collision name="motor6">
      <origin xyz="-0.019596823603742 -0.16945812230148899 0" rpy="2.0708432543841333 -0.23308784096393476 -3.053726568337026"/>
      <geometry><cylinder radius="0.044999999999999998" length="0.035000000000000003"/></geometry>
    </collision>
    <collision name="base_plate">
      <origin xyz="0 0 -0.051967198407125978" rpy="0 0 0"/>
      <geometry><cylinder radius="0.221" length="0.0080000000000000002"/></geometry>
    </collision>
  </link>
  <joint name="platform_free" type="floating">
    <parent link="base"/>
    <child link="platform"/>
    <origin xyz="0 0 0.49999925390546102" rpy="0 0 0"/>
  </joint>
  <link name="platform">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.050000000000000003"/>
      <inertia ixx="1.6200000000000001e-05" ixy="0" ixz="0" iyy="1.6200000000000001e-05" iyz="0" izz="3.2400000000000001e-05"/>
    </inertial>
    <visual name="platform">
      <origin xyz="0 0 0.0030000000000000001" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035999999999999997" length="0.0060000000000000001"/></geometry>
      <material name="platform"><color rgba="0.20000000000000001 0.41999999999999998 0.78000000000000003 1"/></material>
    </visual>
    <visual name="tool">
      <origin xyz="0 0 0.025000000000000001" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.050000000000000003"/></geometry>
      <material name="tool"><color rgba="0.92000000000000004 0.55000000000000004 0.10000000000000001 1"/></material>
    </visual>
    <visual name="marker_bracket">
      <origin xyz="-0.051500000000000004 2.3990133888753383e-19 0.0080000000000000002" rpy="0 0 3.1415926535897931"/>
      <geometry><box size="0.04300000000000001 0.02 0.0040000000000000001"/></geometry>
      <material name="bracket"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="marker_plate">
      <origin xyz="-0.071499999999999994 3.3306690738754697e-19 0.045999999999999999" rpy="1.5707963267948963 0 -1.5707963267948963"/>
      <geometry><box size="0.071999999999999995 0.071999999999999995 0.0030000000000000001"/></geometry>
      <material name="marker"><color rgba="1 1 1 1"/></material>
    </visual>
    <collision name="platform">
      <origin xyz="0 0 0.0030000000000000001" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035999999999999997" length="0.0060000000000000001"/></geometry>
    </collision>
    <collision name="tool">
      <origin xyz="0 0 0.025000000000000001" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.050000000000000003"/></geometry>
    </collision>
    <collision name="marker_bracket">
      <origin xyz="-0.051500000000000004 2.3990133888753383e-19 0.0080000000000000002" rpy="0 0 3.1415926535897931"/>
      <geometry><box size="0.04300000000000001 0.02 0.0040000000000000001"/></geometry>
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
    <origin xyz="0.156553450592571 -0.067757714076421394 0" rpy="1.0707493992056603 -0.23308784096393195 0.95933146594382834"/>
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
    <axis xyz="1 -2.1871259521453534e-18 2.4434354091386952e-16"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg1_proximal">
    <inertial>
      <origin xyz="0.038572944181542307 -8.4363887270105284e-20 9.4250497647910883e-18" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="4.0999999999999999e-07" ixy="1.8628256960516919e-23" ixz="-2.0811303813213776e-21" iyy="8.9272309999999996e-06" iyz="4.5516942667861406e-39" izz="8.9272309999999996e-06"/>
    </inertial>
    <visual name="leg1_proximal_cylinder">
      <origin xyz="0.038572944181542307 -8.4363887270105284e-20 9.4250497647910883e-18" rpy="2.1871259521453534e-18 1.5707963267948963 0"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.077145888363084614"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="leg1_proximal_end0">
      <origin xyz="0 0 0" rpy="2.1871259521453534e-18 1.5707963267948963 0"/>
      <geometry><sphere radius="0.0050000000000000001"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="leg1_proximal_end1">
      <origin xyz="0.077145888363084614 -1.6872777454021057e-19 1.8850099529582177e-17" rpy="2.1871259521453534e-18 1.5707963267948963 0"/>
      <geometry><sphere radius="0.0050000000000000001"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <collision name="leg1_proximal">
      <origin xyz="0.038572944181542307 -8.4363887270105284e-20 9.4250497647910883e-18" rpy="2.1871259521453534e-18 1.5707963267948963 0"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.077145888363084614"/></geometry>
    </collision>
    <collision_checking><capsule name="leg1_proximal"/></collision_checking>
  </link>
  <joint name="leg1_elbow" type="revolute">
    <parent link="leg1_proximal"/>
    <child link="leg1_distal"/>
    <origin xyz="0.077145888363084614 -1.6872777454021057e-19 1.8850099529582177e-17" rpy="0 0 0"/>
    <axis xyz="-2.3888888838976107e-16 -0.21904100089765549 0.97571565526322945"/>
    <limit lower="-1.3099358736406088" upper="1.3080580043508852" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg1_distal">
    <inertial>
      <origin xyz="-0.00024208897474874201 0.2515722840854237 0.056476130732282193" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="0.00066478161406157625" ixy="6.0889128778547721e-07" ixz="1.3669162362513498e-07" iyy="3.2038919613566125e-05" iyz="-0.00014204622084260763" izz="0.00063289386632485749"/>
    </inertial>
    <visual name="leg1_distal_cylinder">
      <origin xyz="-0.00024208897474874201 0.2515722840854237 0.056476130732282193" rpy="0.00093893464486205502 -1.3499648323064362 -1.5707963267948966"/>
      <geometry><cylinder radius="0.0040000000000000001" length="0.51566743573554708"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <visual name="leg1_distal_end0">
      <origin xyz="0 0 0" rpy="0.00093893464486205502 -1.3499648323064362 -1.5707963267948966"/>
      <geometry><sphere radius="0.0040000000000000001"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <visual name="leg1_distal_end1">
      <origin xyz="-0.00048417794949748402 0.50314456817084741 0.11295226146456439" rpy="0.00093893464486205502 -1.3499648323064362 -1.5707963267948966"/>
      <geometry><sphere radius="0.0040000000000000001"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <collision name="leg1_distal">
      <origin xyz="-0.00024208897474874201 0.2515722840854237 0.056476130732282193" rpy="0.00093893464486205502 -1.3499648323064362 -1.5707963267948966"/>
      <geometry><cylinder radius="0.0040000000000000001" length="0.51566743573554708"/></geometry>
    </collision>
    <collision_checking><capsule name="leg1_distal"/></collision_checking>
  </link>
  <joint name="leg1_tip_fixed" type="fixed">
    <parent link="leg1_distal"/>
    <child link="leg1_tip"/>
    <origin xyz="-0.00048417794949748402 0.50314456817084741 0.11295226146456439" rpy="0 0 0"/>
  </joint>
  <link name="leg1_tip"/>
  <joint name="leg1_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg1_ball"/>
    <origin xyz="0.0172751842993824 -0.018849654150980201 0" rpy="0 0 0"/>
  </joint>
  <link name="leg1_ball"/>
  <!-- leg 2 -->
  <joint name="leg2_motor" type="revolute">
    <parent link="base"/>
    <child link="leg2_yoke"/>
    <origin xyz="0.156553450592571 0.067757714076421394 0" rpy="2.0708432543841329 -0.23308784096393165 -0.95933146594382812"/>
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
    <axis xyz="1 -2.1871259521453534e-18 -2.4434354091386952e-16"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg2_proximal">
    <inertial>
      <origin xyz="0.038572944181542307 -8.4363887270105284e-20 -9.4250497647910883e-18" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="4.0999999999999999e-07" ixy="1.8628256960516919e-23" ixz="2.0811303813213776e-21" iyy="8.9272309999999996e-06" iyz="-4.5516942667861406e-39" izz="8.9272309999999996e-06"/>
    </inertial>
    <visual name="leg2_proximal_cylinder">
      <origin xyz="0.038572944181542307 -8.4363887270105284e-20 -9.4250497647910883e-18" rpy="3.1415926535897931 1.5707963267948963 3.1415926535897931"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.077145888363084614"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="leg2_proximal_end0">
      <origin xyz="0 0 0" rpy="3.1415926535897931 1.5707963267948963 3.1415926535897931"/>
      <geometry><sphere radius="0.0050000000000000001"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="leg2_proximal_end1">
      <origin xyz="0.077145888363084614 -1.6872777454021057e-19 -1.8850099529582177e-17" rpy="3.1415926535897931 1.5707963267948963 3.1415926535897931"/>
      <geometry><sphere radius="0.0050000000000000001"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <collision name="leg2_proximal">
      <origin xyz="0.038572944181542307 -8.4363887270105284e-20 -9.4250497647910883e-18" rpy="3.1415926535897931 1.5707963267948963 3.1415926535897931"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.077145888363084614"/></geometry>
    </collision>
    <collision_checking><capsule name="leg2_proximal"/></collision_checking>
  </link>
  <joint name="leg2_elbow" type="revolute">
    <parent link="leg2_proximal"/>
    <child link="leg2_distal"/>
    <origin xyz="0.077145888363084614 -1.6872777454021057e-19 -1.8850099529582177e-17" rpy="0 0 0"/>
    <axis xyz="2.3888888838976107e-16 0.21904100089765549 0.97571565526322945"/>
    <limit lower="-1.3099358736406088" upper="1.3080580043508852" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg2_distal">
    <inertial>
      <origin xyz="-0.00024208897474874201 0.2515722840854237 -0.056476130732282193" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="0.00066478161406157625" ixy="6.0889128778547721e-07" ixz="-1.3669162362513498e-07" iyy="3.2038919613566125e-05" iyz="0.00014204622084260763" izz="0.00063289386632485749"/>
    </inertial>
    <visual name="leg2_distal_cylinder">
      <origin xyz="-0.00024208897474874201 0.2515722840854237 -0.056476130732282193" rpy="-3.1406537189449311 -1.3499648323064362 1.5707963267948966"/>
      <geometry><cylinder radius="0.0040000000000000001" length="0.51566743573554708"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <visual name="leg2_distal_end0">
      <origin xyz="0 0 0" rpy="-3.1406537189449311 -1.3499648323064362 1.5707963267948966"/>
      <geometry><sphere radius="0.0040000000000000001"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <visual name="leg2_distal_end1">
      <origin xyz="-0.00048417794949748402 0.50314456817084741 -0.11295226146456439" rpy="-3.1406537189449311 -1.3499648323064362 1.5707963267948966"/>
      <geometry><sphere radius="0.0040000000000000001"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <collision name="leg2_distal">
      <origin xyz="-0.00024208897474874201 0.2515722840854237 -0.056476130732282193" rpy="-3.1406537189449311 -1.3499648323064362 1.5707963267948966"/>
      <geometry><cylinder radius="0.0040000000000000001" length="0.51566743573554708"/></geometry>
    </collision>
    <collision_checking><capsule name="leg2_distal"/></collision_checking>
  </link>
  <joint name="leg2_tip_fixed" type="fixed">
    <parent link="leg2_distal"/>
    <child link="leg2_tip"/>
    <origin xyz="-0.00048417794949748402 0.50314456817084741 -0.11295226146456439" rpy="0 0 0"/>
  </joint>
  <link name="leg2_tip"/>
  <joint name="leg2_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg2_ball"/>
    <origin xyz="0.0172751842993824 0.018849654150980201 0" rpy="0 0 0"/>
  </joint>
  <link name="leg2_ball"/>
  <!-- leg 3 -->
  <joint name="leg3_motor" type="revolute">
    <parent link="base"/>
    <child link="leg3_yoke"/>
    <origin xyz="-0.019596823603742 0.16945812230148899 0" rpy="1.0707493992056596 -0.23308784096393553 3.0537265683370252"/>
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
    <axis xyz="1 -1.7596701202373701e-17 -6.2991617867246606e-15"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg3_proximal">
    <inertial>
      <origin xyz="0.038572944181542258 -6.7875657325843834e-19 -2.4297721598983433e-16" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="4.0999999999999999e-07" ixy="1.4987516897859454e-22" ixz="5.3651416043906665e-20" iyy="8.9272309999999996e-06" iyz="-9.4408793720886432e-37" izz="8.9272309999999996e-06"/>
    </inertial>
    <visual name="leg3_proximal_cylinder">
      <origin xyz="0.038572944181542258 -6.7875657325843834e-19 -2.4297721598983433e-16" rpy="3.1415926535897931 1.5707963267948903 3.1415926535897931"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.077145888363084517"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="leg3_proximal_end0">
      <origin xyz="0 0 0" rpy="3.1415926535897931 1.5707963267948903 3.1415926535897931"/>
      <geometry><sphere radius="0.0050000000000000001"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="leg3_proximal_end1">
      <origin xyz="0.077145888363084517 -1.3575131465168767e-18 -4.8595443197966866e-16" rpy="3.1415926535897931 1.5707963267948903 3.1415926535897931"/>
      <geometry><sphere radius="0.0050000000000000001"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <collision name="leg3_proximal">
      <origin xyz="0.038572944181542258 -6.7875657325843834e-19 -2.4297721598983433e-16" rpy="3.1415926535897931 1.5707963267948903 3.1415926535897931"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.077145888363084517"/></geometry>
    </collision>
    <collision_checking><capsule name="leg3_proximal"/></collision_checking>
  </link>
  <joint name="leg3_elbow" type="revolute">
    <parent link="leg3_proximal"/>
    <child link="leg3_distal"/>
    <origin xyz="0.077145888363084517 -1.3575131465168767e-18 -4.8595443197966866e-16" rpy="0 0 0"/>
    <axis xyz="6.1423363712992809e-15 -0.21904100089765696 0.97571565526322912"/>
    <limit lower="-1.3099358736406062" upper="1.3080580043508878" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg3_distal">
    <inertial>
      <origin xyz="-0.00024208897474763445 0.25157228408542343 0.056476130732282533" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="0.00066478161406157625" ixy="6.0889128778269175e-07" ixz="1.3669162362451064e-07" iyy="3.2038919613566721e-05" iyz="-0.00014204622084260853" izz="0.00063289386632485705"/>
    </inertial>
    <visual name="leg3_distal_cylinder">
      <origin xyz="-0.00024208897474763445 0.25157228408542343 0.056476130732282533" rpy="0.00093893464485761413 -1.3499648323064344 -1.5707963267948966"/>
      <geometry><cylinder radius="0.0040000000000000001" length="0.51566743573554674"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <visual name="leg3_distal_end0">
      <origin xyz="0 0 0" rpy="0.00093893464485761413 -1.3499648323064344 -1.5707963267948966"/>
      <geometry><sphere radius="0.0040000000000000001"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <visual name="leg3_distal_end1">
      <origin xyz="-0.00048417794949526889 0.50314456817084685 0.11295226146456507" rpy="0.00093893464485761413 -1.3499648323064344 -1.5707963267948966"/>
      <geometry><sphere radius="0.0040000000000000001"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <collision name="leg3_distal">
      <origin xyz="-0.00024208897474763445 0.25157228408542343 0.056476130732282533" rpy="0.00093893464485761413 -1.3499648323064344 -1.5707963267948966"/>
      <geometry><cylinder radius="0.0040000000000000001" length="0.51566743573554674"/></geometry>
    </collision>
    <collision_checking><capsule name="leg3_distal"/></collision_checking>
  </link>
  <joint name="leg3_tip_fixed" type="fixed">
    <parent link="leg3_distal"/>
    <child link="leg3_tip"/>
    <origin xyz="-0.00048417794949526889 0.50314456817084685 0.11295226146456507" rpy="0 0 0"/>
  </joint>
  <link name="leg3_tip"/>
  <joint name="leg3_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg3_ball"/>
    <origin xyz="0.0076866871976084003 0.024385575533813299 0" rpy="0 0 0"/>
  </joint>
  <link name="leg3_ball"/>
  <!-- leg 4 -->
  <joint name="leg4_motor" type="revolute">
    <parent link="base"/>
    <child link="leg4_yoke"/>
    <origin xyz="-0.13695662698882899 0.101700408225068 0" rpy="2.0708432543841333 -0.23308784096393276 1.135063636449366"/>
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
    <axis xyz="1 -3.7305347840313222e-17 8.5748381666100234e-16"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg4_proximal">
    <inertial>
      <origin xyz="0.038572944181542286 -1.438977099917421e-18 3.3075675396640682e-17" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="4.0999999999999999e-07" ixy="3.1773826509129878e-22" ixz="-7.3033877452634053e-21" iyy="8.9272309999999996e-06" iyz="2.7245542024973223e-37" izz="8.9272309999999996e-06"/>
    </inertial>
    <visual name="leg4_proximal_cylinder">
      <origin xyz="0.038572944181542286 -1.438977099917421e-18 3.3075675396640682e-17" rpy="3.7305347840313222e-17 1.5707963267948957 0"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.077145888363084572"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="leg4_proximal_end0">
      <origin xyz="0 0 0" rpy="3.7305347840313222e-17 1.5707963267948957 0"/>
      <geometry><sphere radius="0.0050000000000000001"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="leg4_proximal_end1">
      <origin xyz="0.077145888363084572 -2.8779541998348421e-18 6.6151350793281365e-17" rpy="3.7305347840313222e-17 1.5707963267948957 0"/>
      <geometry><sphere radius="0.0050000000000000001"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <collision name="leg4_proximal">
      <origin xyz="0.038572944181542286 -1.438977099917421e-18 3.3075675396640682e-17" rpy="3.7305347840313222e-17 1.5707963267948957 0"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.077145888363084572"/></geometry>
    </collision>
    <collision_checking><capsule name="leg4_proximal"/></collision_checking>
  </link>
  <joint name="leg4_elbow" type="revolute">
    <parent link="leg4_proximal"/>
    <child link="leg4_distal"/>
    <origin xyz="0.077145888363084572 -2.8779541998348421e-18 6.6151350793281365e-17" rpy="0 0 0"/>
    <axis xyz="-8.2848898332122734e-16 0.21904100089765538 0.97571565526322945"/>
    <limit lower="-1.3099358736406082" upper="1.3080580043508858" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg4_distal">
    <inertial>
      <origin xyz="-0.000242088974748485 0.2515722840854237 -0.056476130732282165" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="0.00066478161406157625" ixy="6.0889128778483082e-07" ixz="-1.3669162362498982e-07" iyy="3.2038919613566125e-05" iyz="0.00014204622084260758" izz="0.00063289386632485749"/>
    </inertial>
    <visual name="leg4_distal_cylinder">
      <origin xyz="-0.000242088974748485 0.2515722840854237 -0.056476130732282165" rpy="-3.1406537189449324 -1.3499648323064364 1.5707963267948966"/>
      <geometry><cylinder radius="0.0040000000000000001" length="0.51566743573554708"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <visual name="leg4_distal_end0">
      <origin xyz="0 0 0" rpy="-3.1406537189449324 -1.3499648323064364 1.5707963267948966"/>
      <geometry><sphere radius="0.0040000000000000001"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <visual name="leg4_distal_end1">
      <origin xyz="-0.00048417794949697 0.50314456817084741 -0.11295226146456433" rpy="-3.1406537189449324 -1.3499648323064364 1.5707963267948966"/>
      <geometry><sphere radius="0.0040000000000000001"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <collision name="leg4_distal">
      <origin xyz="-0.000242088974748485 0.2515722840854237 -0.056476130732282165" rpy="-3.1406537189449324 -1.3499648323064364 1.5707963267948966"/>
      <geometry><cylinder radius="0.0040000000000000001" length="0.51566743573554708"/></geometry>
    </collision>
    <collision_checking><capsule name="leg4_distal"/></collision_checking>
  </link>
  <joint name="leg4_tip_fixed" type="fixed">
    <parent link="leg4_distal"/>
    <child link="leg4_tip"/>
    <origin xyz="-0.00048417794949697 0.50314456817084741 -0.11295226146456433" rpy="0 0 0"/>
  </joint>
  <link name="leg4_tip"/>
  <joint name="leg4_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg4_ball"/>
    <origin xyz="-0.024961871496990799 0.0055359213828332001 0" rpy="0 0 0"/>
  </joint>
  <link name="leg4_ball"/>
  <!-- leg 5 -->
  <joint name="leg5_motor" type="revolute">
    <parent link="base"/>
    <child link="leg5_yoke"/>
    <origin xyz="-0.13695662698882899 -0.101700408225067 0" rpy="1.0707493992056603 -0.23308784096392854 -1.1350636364493694"/>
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
    <axis xyz="1 -6.3329969120551575e-17 1.750923805352961e-15"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg5_proximal">
    <inertial>
      <origin xyz="0.038572944181542716 -2.4428233639058598e-18 6.7538286210014129e-17" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="4.0999999999999999e-07" ixy="5.3939597622260462e-22" ixz="-1.4913022513590205e-20" iyy="8.9272309999999996e-06" iyz="9.4444125527975794e-37" izz="8.9272309999999996e-06"/>
    </inertial>
    <visual name="leg5_proximal_cylinder">
      <origin xyz="0.038572944181542716 -2.4428233639058598e-18 6.7538286210014129e-17" rpy="6.3329969120551575e-17 1.5707963267948948 0"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.077145888363085433"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="leg5_proximal_end0">
      <origin xyz="0 0 0" rpy="6.3329969120551575e-17 1.5707963267948948 0"/>
      <geometry><sphere radius="0.0050000000000000001"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="leg5_proximal_end1">
      <origin xyz="0.077145888363085433 -4.8856467278117196e-18 1.3507657242002826e-16" rpy="6.3329969120551575e-17 1.5707963267948948 0"/>
      <geometry><sphere radius="0.0050000000000000001"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <collision name="leg5_proximal">
      <origin xyz="0.038572944181542716 -2.4428233639058598e-18 6.7538286210014129e-17" rpy="6.3329969120551575e-17 1.5707963267948948 0"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.077145888363085433"/></geometry>
    </collision>
    <collision_checking><capsule name="leg5_proximal"/></collision_checking>
  </link>
  <joint name="leg5_elbow" type="revolute">
    <parent link="leg5_proximal"/>
    <child link="leg5_distal"/>
    <origin xyz="0.077145888363085433 -4.8856467278117196e-18 1.3507657242002826e-16" rpy="0 0 0"/>
    <axis xyz="-1.7222756278789349e-15 -0.21904100089765577 0.97571565526322945"/>
    <limit lower="-1.3099358736406124" upper="1.3080580043508816" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg5_distal">
    <inertial>
      <origin xyz="-0.00024208897474969269 0.25157228408542359 0.056476130732282241" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="0.00066478161406157625" ixy="6.0889128778786839e-07" ixz="1.3669162362567198e-07" iyy="3.2038919613566423e-05" iyz="-0.00014204622084260777" izz="0.00063289386632485738"/>
    </inertial>
    <visual name="leg5_distal_cylinder">
      <origin xyz="-0.00024208897474969269 0.25157228408542359 0.056476130732282241" rpy="0.00093893464486560774 -1.3499648323064362 -1.5707963267948966"/>
      <geometry><cylinder radius="0.0040000000000000001" length="0.51566743573554696"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <visual name="leg5_distal_end0">
      <origin xyz="0 0 0" rpy="0.00093893464486560774 -1.3499648323064362 -1.5707963267948966"/>
      <geometry><sphere radius="0.0040000000000000001"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <visual name="leg5_distal_end1">
      <origin xyz="-0.00048417794949938539 0.50314456817084718 0.11295226146456448" rpy="0.00093893464486560774 -1.3499648323064362 -1.5707963267948966"/>
      <geometry><sphere radius="0.0040000000000000001"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <collision name="leg5_distal">
      <origin xyz="-0.00024208897474969269 0.25157228408542359 0.056476130732282241" rpy="0.00093893464486560774 -1.3499648323064362 -1.5707963267948966"/>
      <geometry><cylinder radius="0.0040000000000000001" length="0.51566743573554696"/></geometry>
    </collision>
    <collision_checking><capsule name="leg5_distal"/></collision_checking>
  </link>
  <joint name="leg5_tip_fixed" type="fixed">
    <parent link="leg5_distal"/>
    <child link="leg5_tip"/>
    <origin xyz="-0.00048417794949938539 0.50314456817084718 0.11295226146456448" rpy="0 0 0"/>
  </joint>
  <link name="leg5_tip"/>
  <joint name="leg5_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg5_ball"/>
    <origin xyz="-0.024961871496990799 -0.0055359213828331802 0" rpy="0 0 0"/>
  </joint>
  <link name="leg5_ball"/>
  <!-- leg 6 -->
  <joint name="leg6_motor" type="revolute">
    <parent link="base"/>
    <child link="leg6_yoke"/>
    <origin xyz="-0.019596823603742 -0.16945812230148899 0" rpy="2.0708432543841333 -0.23308784096393476 -3.053726568337026"/>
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
    <axis xyz="1 3.015346997039326e-17 5.2423069743569272e-15"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg6_proximal">
    <inertial>
      <origin xyz="0.038572944181542251 1.1631081140477896e-18 2.0221121430437939e-16" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="4.0999999999999999e-07" ixy="-2.5682406918940256e-22" ixz="-4.4649939473509029e-20" iyy="8.9272309999999996e-06" iyz="-1.3463506090943309e-36" izz="8.9272309999999996e-06"/>
    </inertial>
    <visual name="leg6_proximal_cylinder">
      <origin xyz="0.038572944181542251 1.1631081140477896e-18 2.0221121430437939e-16" rpy="-3.015346997039326e-17 1.5707963267948915 0"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.077145888363084503"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="leg6_proximal_end0">
      <origin xyz="0 0 -2.4651903288156619e-32" rpy="-3.015346997039326e-17 1.5707963267948915 0"/>
      <geometry><sphere radius="0.0050000000000000001"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <visual name="leg6_proximal_end1">
      <origin xyz="0.077145888363084503 2.3262162280955792e-18 4.0442242860875882e-16" rpy="-3.015346997039326e-17 1.5707963267948915 0"/>
      <geometry><sphere radius="0.0050000000000000001"/></geometry>
      <material name="proximal"><color rgba="0.71999999999999997 0.73999999999999999 0.78000000000000003 1"/></material>
    </visual>
    <collision name="leg6_proximal">
      <origin xyz="0.038572944181542251 1.1631081140477896e-18 2.0221121430437939e-16" rpy="-3.015346997039326e-17 1.5707963267948915 0"/>
      <geometry><cylinder radius="0.0050000000000000001" length="0.077145888363084503"/></geometry>
    </collision>
    <collision_checking><capsule name="leg6_proximal"/></collision_checking>
  </link>
  <joint name="leg6_elbow" type="revolute">
    <parent link="leg6_proximal"/>
    <child link="leg6_distal"/>
    <origin xyz="0.077145888363084503 2.3262162280955792e-18 4.0442242860875877e-16" rpy="0 0 0"/>
    <axis xyz="-5.1216058308185189e-15 0.21904100089765657 0.97571565526322923"/>
    <limit lower="-1.3099358736406059" upper="1.308058004350888" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg6_distal">
    <inertial>
      <origin xyz="-0.00024208897474768502 0.25157228408542359 -0.056476130732282456" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="0.00066478161406157625" ixy="6.088912877828188e-07" ixz="-1.3669162362453886e-07" iyy="3.2038919613566423e-05" iyz="0.00014204622084260831" izz="0.00063289386632485716"/>
    </inertial>
    <visual name="leg6_distal_cylinder">
      <origin xyz="-0.00024208897474768502 0.25157228408542359 -0.056476130732282456" rpy="-3.1406537189449355 -1.349964832306435 1.5707963267948966"/>
      <geometry><cylinder radius="0.0040000000000000001" length="0.51566743573554696"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <visual name="leg6_distal_end0">
      <origin xyz="0 0 0" rpy="-3.1406537189449355 -1.349964832306435 1.5707963267948966"/>
      <geometry><sphere radius="0.0040000000000000001"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <visual name="leg6_distal_end1">
      <origin xyz="-0.00048417794949537005 0.50314456817084718 -0.11295226146456491" rpy="-3.1406537189449355 -1.349964832306435 1.5707963267948966"/>
      <geometry><sphere radius="0.0040000000000000001"/></geometry>
      <material name="distal"><color rgba="0.22 0.22 0.23999999999999999 1"/></material>
    </visual>
    <collision name="leg6_distal">
      <origin xyz="-0.00024208897474768502 0.25157228408542359 -0.056476130732282456" rpy="-3.1406537189449355 -1.349964832306435 1.5707963267948966"/>
      <geometry><cylinder radius="0.0040000000000000001" length="0.51566743573554696"/></geometry>
    </collision>
    <collision_checking><capsule name="leg6_distal"/></collision_checking>
  </link>
  <joint name="leg6_tip_fixed" type="fixed">
    <parent link="leg6_distal"/>
    <child link="leg6_tip"/>
    <origin xyz="-0.00048417794949537005 0.50314456817084718 -0.11295226146456491" rpy="0 0 0"/>
  </joint>
  <link name="leg6_tip"/>
  <joint name="leg6_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg6_ball"/>
    <origin xyz="0.00768668719760837 -0.024385575533813399 0" rpy="0 0 0"/>
  </joint>
  <link name="leg6_ball"/>
</robot>
