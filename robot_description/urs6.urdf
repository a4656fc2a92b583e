<?xml version="1.0"?>
<!-- Generated from urs6.yaml by urs6_pin.urdf; do not edit: run `urs6 urdf` -->
<robot name="urs6">
  <link name="base"/>
  <joint name="platform_free" type="floating">
    <parent link="base"/>
    <child link="platform"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="platform">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.059999999999999998"/>
      <inertia ixx="2.4000000000000001e-05" ixy="0" ixz="0" iyy="2.4000000000000001e-05" iyz="0" izz="4.8000000000000001e-05"/>
    </inertial>
  </link>
  <!-- leg 1 -->
  <joint name="leg1_motor" type="revolute">
    <parent link="base"/>
    <child link="leg1_yoke"/>
    <origin xyz="0.062096180853935 -0.050438718494381002 0" rpy="1.194355666090789 -0.39666220010250741 1.2772469544824416"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="2.5" velocity="20.0"/>
  </joint>
  <link name="leg1_yoke">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0040000000000000001"/>
      <inertia ixx="1.9999999999999999e-07" ixy="0" ixz="0" iyy="1.9999999999999999e-07" iyz="0" izz="1.9999999999999999e-07"/>
    </inertial>
  </link>
  <joint name="leg1_twist" type="revolute">
    <parent link="leg1_yoke"/>
    <child link="leg1_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 -2.3284267379289295e-17 4.5814121589303259e-15"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg1_proximal">
    <inertial>
      <origin xyz="0.049999999999999947 -1.1642133689644635e-18 2.2907060794651606e-16" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.2999999999999999e-07" ixy="3.8271581910514294e-22" ixz="-7.5303159790325321e-20" iyy="1.6666669999999999e-05" iyz="1.7533789070632809e-36" izz="1.6666669999999999e-05"/>
    </inertial>
  </link>
  <joint name="leg1_elbow" type="revolute">
    <parent link="leg1_proximal"/>
    <child link="leg1_distal"/>
    <origin xyz="0.099999999999999895 -2.328426737928927e-18 4.5814121589303212e-16" rpy="0 0 0"/>
    <axis xyz="-4.5395027181438987e-15 -0.14007878747031133 0.9901403604039416"/>
    <limit lower="-1.304941120627537" upper="1.313052757363957" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg1_distal">
    <inertial>
      <origin xyz="0.0004055807246319663 0.099013221608563615 0.014007763526373678" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="7.9998685679162133e-05" ixy="-3.208612551871932e-07" ixz="-4.5393418317467521e-08" iyy="1.6690916604090335e-06" iyz="-1.1081760829526855e-05" izz="7.8432222660428856e-05"/>
    </inertial>
  </link>
  <joint name="leg1_tip_fixed" type="fixed">
    <parent link="leg1_distal"/>
    <child link="leg1_tip"/>
    <origin xyz="0.00081116144926393261 0.19802644321712723 0.028015527052747357" rpy="0 0 0"/>
  </joint>
  <link name="leg1_tip"/>
  <joint name="leg1_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg1_ball"/>
    <origin xyz="0.022519192163224001 -0.019821351727766001 0" rpy="0 0 0"/>
  </joint>
  <link name="leg1_ball"/>
  <!-- leg 2 -->
  <joint name="leg2_motor" type="revolute">
    <parent link="base"/>
    <child link="leg2_yoke"/>
    <origin xyz="0.062096180853935 0.050438718494381002 0" rpy="1.9472369874990041 -0.39666220010250752 -1.2772469544824416"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="2.5" velocity="20.0"/>
  </joint>
  <link name="leg2_yoke">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0040000000000000001"/>
      <inertia ixx="1.9999999999999999e-07" ixy="0" ixz="0" iyy="1.9999999999999999e-07" iyz="0" izz="1.9999999999999999e-07"/>
    </inertial>
  </link>
  <joint name="leg2_twist" type="revolute">
    <parent link="leg2_yoke"/>
    <child link="leg2_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 -2.3284267379289295e-17 -4.5814121589303259e-15"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg2_proximal">
    <inertial>
      <origin xyz="0.049999999999999947 -1.1642133689644635e-18 -2.2907060794651606e-16" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.2999999999999999e-07" ixy="3.8271581910514294e-22" ixz="7.5303159790325321e-20" iyy="1.6666669999999999e-05" iyz="-1.7533789070632809e-36" izz="1.6666669999999999e-05"/>
    </inertial>
  </link>
  <joint name="leg2_elbow" type="revolute">
    <parent link="leg2_proximal"/>
    <child link="leg2_distal"/>
    <origin xyz="0.099999999999999895 -2.328426737928927e-18 -4.5814121589303212e-16" rpy="0 0 0"/>
    <axis xyz="4.5395027181438987e-15 0.14007878747031133 0.9901403604039416"/>
    <limit lower="-1.304941120627537" upper="1.313052757363957" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg2_distal">
    <inertial>
      <origin xyz="0.0004055807246319663 0.099013221608563615 -0.014007763526373678" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="7.9998685679162133e-05" ixy="-3.208612551871932e-07" ixz="4.5393418317467521e-08" iyy="1.6690916604090335e-06" iyz="1.1081760829526855e-05" izz="7.8432222660428856e-05"/>
    </inertial>
  </link>
  <joint name="leg2_tip_fixed" type="fixed">
    <parent link="leg2_distal"/>
    <child link="leg2_tip"/>
    <origin xyz="0.00081116144926393261 0.19802644321712723 -0.028015527052747357" rpy="0 0 0"/>
  </joint>
  <link name="leg2_tip"/>
  <joint name="leg2_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg2_ball"/>
    <origin xyz="0.022519192163224001 0.019821351727766001 0" rpy="0 0 0"/>
  </joint>
  <link name="leg2_ball"/>
  <!-- leg 3 -->
  <joint name="leg3_motor" type="revolute">
    <parent link="base"/>
    <child link="leg3_yoke"/>
    <origin xyz="0.012633121123498001 0.078996229344690999 0" rpy="1.1943556660907886 -0.39666220010250841 -2.9115432503039496"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="2.5" velocity="20.0"/>
  </joint>
  <link name="leg3_yoke">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0040000000000000001"/>
      <inertia ixx="1.9999999999999999e-07" ixy="0" ixz="0" iyy="1.9999999999999999e-07" iyz="0" izz="1.9999999999999999e-07"/>
    </inertial>
  </link>
  <joint name="leg3_twist" type="revolute">
    <parent link="leg3_yoke"/>
    <child link="leg3_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 1.3312297736498119e-17 4.9712494171260612e-15"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg3_proximal">
    <inertial>
      <origin xyz="0.049999999999999795 6.6561488682490326e-19 2.4856247085630204e-16" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.2999999999999999e-07" ixy="-2.1880984483656653e-22" ixz="-8.1710786156993417e-20" iyy="1.6666669999999999e-05" iyz="-1.0877583136052252e-36" izz="1.6666669999999999e-05"/>
    </inertial>
  </link>
  <joint name="leg3_elbow" type="revolute">
    <parent link="leg3_proximal"/>
    <child link="leg3_distal"/>
    <origin xyz="0.099999999999999589 1.3312297736498065e-18 4.9712494171260409e-16" rpy="0 0 0"/>
    <axis xyz="-4.9203699190057118e-15 -0.14007878747030933 0.99014036040394182"/>
    <limit lower="-1.3049411206275361" upper="1.3130527573639579" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg3_distal">
    <inertial>
      <origin xyz="0.00040558072463204518 0.099013221608563726 0.014007763526373489" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="7.9998685679162133e-05" ixy="-3.2086125518725535e-07" ixz="-4.5393418317475647e-08" iyy="1.669091660408998e-06" iyz="-1.1081760829526699e-05" izz="7.8432222660428897e-05"/>
    </inertial>
  </link>
  <joint name="leg3_tip_fixed" type="fixed">
    <parent link="leg3_distal"/>
    <child link="leg3_tip"/>
    <origin xyz="0.00081116144926409036 0.19802644321712745 0.028015527052746979" rpy="0 0 0"/>
  </joint>
  <link name="leg3_tip"/>
  <joint name="leg3_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg3_ball"/>
    <origin xyz="0.0059061980519799998 0.029412868349938 0" rpy="0 0 0"/>
  </joint>
  <link name="leg3_ball"/>
  <!-- leg 4 -->
  <joint name="leg4_motor" type="revolute">
    <parent link="base"/>
    <child link="leg4_yoke"/>
    <origin xyz="-0.074729301977432994 0.028557510850310001 0" rpy="1.9472369874990043 -0.39666220010250675 0.81714814791075407"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="2.5" velocity="20.0"/>
  </joint>
  <link name="leg4_yoke">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0040000000000000001"/>
      <inertia ixx="1.9999999999999999e-07" ixy="0" ixz="0" iyy="1.9999999999999999e-07" iyz="0" izz="1.9999999999999999e-07"/>
    </inertial>
  </link>
  <joint name="leg4_twist" type="revolute">
    <parent link="leg4_yoke"/>
    <child link="leg4_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 -3.3384456456361771e-17 -7.7988486829682528e-15"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg4_proximal">
    <inertial>
      <origin xyz="0.049999999999999892 -1.669222822818085e-18 -3.8994243414841182e-16" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.2999999999999999e-07" ixy="5.4872929390258773e-22" ixz="1.2818710218188378e-19" iyy="1.6666669999999999e-05" iyz="-4.2794567310582967e-36" izz="1.6666669999999999e-05"/>
    </inertial>
  </link>
  <joint name="leg4_elbow" type="revolute">
    <parent link="leg4_proximal"/>
    <child link="leg4_distal"/>
    <origin xyz="0.099999999999999784 -3.33844564563617e-18 -7.7988486829682364e-16" rpy="0 0 0"/>
    <axis xyz="7.7266312998707527e-15 0.14007878747031074 0.9901403604039416"/>
    <limit lower="-1.3049411206275392" upper="1.3130527573639548" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg4_distal">
    <inertial>
      <origin xyz="0.00040558072463168246 0.099013221608563753 -0.014007763526373642" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="7.9998685679162133e-05" ixy="-3.2086125518696831e-07" ixz="4.5393418317435519e-08" iyy="1.6690916604090158e-06" iyz="1.1081760829526813e-05" izz="7.8432222660428856e-05"/>
    </inertial>
  </link>
  <joint name="leg4_tip_fixed" type="fixed">
    <parent link="leg4_distal"/>
    <child link="leg4_tip"/>
    <origin xyz="0.00081116144926336492 0.19802644321712751 -0.028015527052747284" rpy="0 0 0"/>
  </joint>
  <link name="leg4_tip"/>
  <joint name="leg4_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg4_ball"/>
    <origin xyz="-0.028425390215203999 0.0095915166221719993 0" rpy="0 0 0"/>
  </joint>
  <link name="leg4_ball"/>
  <!-- leg 5 -->
  <joint name="leg5_motor" type="revolute">
    <parent link="base"/>
    <child link="leg5_yoke"/>
    <origin xyz="-0.074729301977432994 -0.028557510850310001 0" rpy="1.194355666090789 -0.39666220010250663 -0.81714814791075474"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="2.5" velocity="20.0"/>
  </joint>
  <link name="leg5_yoke">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0040000000000000001"/>
      <inertia ixx="1.9999999999999999e-07" ixy="0" ixz="0" iyy="1.9999999999999999e-07" iyz="0" izz="1.9999999999999999e-07"/>
    </inertial>
  </link>
  <joint name="leg5_twist" type="revolute">
    <parent link="leg5_yoke"/>
    <child link="leg5_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 9.5081065439956989e-18 7.1018112936352421e-15"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg5_proximal">
    <inertial>
      <origin xyz="0.049999999999999899 4.7540532719978394e-19 3.550905646817614e-16" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.2999999999999999e-07" ixy="-1.5628160958849778e-22" ixz="-1.1673012863575558e-19" iyy="1.6666669999999999e-05" iyz="-1.1098824999630871e-36" izz="1.6666669999999999e-05"/>
    </inertial>
  </link>
  <joint name="leg5_elbow" type="revolute">
    <parent link="leg5_proximal"/>
    <child link="leg5_distal"/>
    <origin xyz="0.099999999999999797 9.5081065439956788e-19 7.1018112936352279e-16" rpy="0 0 0"/>
    <axis xyz="-7.0304581097649595e-15 -0.14007878747031074 0.9901403604039416"/>
    <limit lower="-1.3049411206275392" upper="1.3130527573639548" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg5_distal">
    <inertial>
      <origin xyz="0.00040558072463168159 0.099013221608563753 0.014007763526373642" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="7.9998685679162133e-05" ixy="-3.2086125518696762e-07" ixz="-4.5393418317435413e-08" iyy="1.6690916604090158e-06" iyz="-1.1081760829526813e-05" izz="7.8432222660428856e-05"/>
    </inertial>
  </link>
  <joint name="leg5_tip_fixed" type="fixed">
    <parent link="leg5_distal"/>
    <child link="leg5_tip"/>
    <origin xyz="0.00081116144926336319 0.19802644321712751 0.028015527052747284" rpy="0 0 0"/>
  </joint>
  <link name="leg5_tip"/>
  <joint name="leg5_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg5_ball"/>
    <origin xyz="-0.028425390215203999 -0.0095915166221719993 0" rpy="0 0 0"/>
  </joint>
  <link name="leg5_ball"/>
  <!-- leg 6 -->
  <joint name="leg6_motor" type="revolute">
    <parent link="base"/>
    <child link="leg6_yoke"/>
    <origin xyz="0.012633121123498001 -0.078996229344690999 0" rpy="1.947236987499005 -0.3966622001025108 2.9115432503039473"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="2.5" velocity="20.0"/>
  </joint>
  <link name="leg6_yoke">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0040000000000000001"/>
      <inertia ixx="1.9999999999999999e-07" ixy="0" ixz="0" iyy="1.9999999999999999e-07" iyz="0" izz="1.9999999999999999e-07"/>
    </inertial>
  </link>
  <joint name="leg6_twist" type="revolute">
    <parent link="leg6_yoke"/>
    <child link="leg6_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 1.7116488929000482e-17 3.5635900846798573e-15"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg6_proximal">
    <inertial>
      <origin xyz="0.049999999999999906 8.5582444645002257e-19 1.7817950423399253e-16" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.2999999999999999e-07" ixy="-2.8133808008463431e-22" ixz="-5.8573554237154868e-20" iyy="1.6666669999999999e-05" iyz="-1.0025735926324705e-36" izz="1.6666669999999999e-05"/>
    </inertial>
  </link>
  <joint name="leg6_elbow" type="revolute">
    <parent link="leg6_proximal"/>
    <child link="leg6_distal"/>
    <origin xyz="0.099999999999999811 1.7116488929000451e-18 3.5635900846798505e-16" rpy="0 0 0"/>
    <axis xyz="-3.530852027791749e-15 0.14007878747031377 0.99014036040394127"/>
    <limit lower="-1.3049411206275356" upper="1.3130527573639583" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg6_distal">
    <inertial>
      <origin xyz="0.00040558072463219502 0.099013221608563601 -0.01400776352637392" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="7.9998685679162133e-05" ixy="-3.2086125518737399e-07" ixz="4.5393418317493878e-08" iyy="1.6690916604090865e-06" iyz="1.1081760829527041e-05" izz="7.8432222660428802e-05"/>
    </inertial>
  </link>
  <joint name="leg6_tip_fixed" type="fixed">
    <parent link="leg6_distal"/>
    <child link="leg6_tip"/>
    <origin xyz="0.00081116144926439003 0.1980264432171272 -0.028015527052747839" rpy="0 0 0"/>
  </joint>
  <link name="leg6_tip"/>
  <joint name="leg6_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg6_ball"/>
    <origin xyz="0.0059061980519799998 -0.029412868349938 0" rpy="0 0 0"/>
  </joint>
  <link name="leg6_ball"/>
</robot>
