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
      <mass value="0.050000000000000003"/>
      <inertia ixx="1.1250000000000001e-05" ixy="0" ixz="0" iyy="1.1250000000000001e-05" iyz="0" izz="2.2500000000000001e-05"/>
    </inertial>
  </link>
  <!-- leg 1 -->
  <joint name="leg1_motor" type="revolute">
    <parent link="base"/>
    <child link="leg1_yoke"/>
    <origin xyz="0.098306837875778 -0.033560956881006999 0" rpy="1.4427189062122907 -0.42972766612090529 -3.0471147368029663"/>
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
  <joint name="leg1_twist" type="revolute">
    <parent link="leg1_yoke"/>
    <child link="leg1_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 -3.7086766826258672e-18 -6.1679972903645032e-15"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg1_proximal">
    <inertial>
      <origin xyz="0.075703388243878192 -2.8075939077584422e-19 -4.6693829355965266e-16" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="4.0999999999999999e-07" ixy="1.2600607314243012e-22" ixz="2.0956399929737018e-19" iyy="3.438602e-05" iyz="-7.7720511771198031e-37" izz="3.438602e-05"/>
    </inertial>
  </link>
  <joint name="leg1_elbow" type="revolute">
    <parent link="leg1_proximal"/>
    <child link="leg1_distal"/>
    <origin xyz="0.15140677648775638 -5.6151878155168844e-19 -9.3387658711930532e-16" rpy="0 0 0"/>
    <axis xyz="6.0072011811789117e-15 -0.22626137008728872 0.97406662626651108"/>
    <limit lower="-1.0562081575370759" upper="1.5617857204544181" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg1_distal">
    <inertial>
      <origin xyz="0.043768345390270094 0.1650440027542236 0.038337297655903164" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="0.00028710210185947665" ixy="-7.2201649362394702e-05" ixz="-1.6771382641363147e-05" iyy="3.3987583612587766e-05" iyz="-6.3242420936218894e-05" izz="0.00029155911452793552"/>
    </inertial>
  </link>
  <joint name="leg1_tip_fixed" type="fixed">
    <parent link="leg1_distal"/>
    <child link="leg1_tip"/>
    <origin xyz="0.087536690780540188 0.33008800550844719 0.076674595311806329" rpy="0 0 0"/>
  </joint>
  <link name="leg1_tip"/>
  <joint name="leg1_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg1_ball"/>
    <origin xyz="0.018710007260140001 -0.0070665145811430003 0" rpy="0 0 0"/>
  </joint>
  <link name="leg1_ball"/>
  <!-- leg 2 -->
  <joint name="leg2_motor" type="revolute">
    <parent link="base"/>
    <child link="leg2_yoke"/>
    <origin xyz="0.098306837875778 0.033560956881006999 0" rpy="1.6988737473775024 -0.42972766612090563 3.0471147368029663"/>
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
  <joint name="leg2_twist" type="revolute">
    <parent link="leg2_yoke"/>
    <child link="leg2_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 -3.7086766826258672e-18 6.1679972903645032e-15"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg2_proximal">
    <inertial>
      <origin xyz="0.075703388243878192 -2.8075939077584422e-19 4.6693829355965266e-16" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="4.0999999999999999e-07" ixy="1.2600607314243012e-22" ixz="-2.0956399929737018e-19" iyy="3.438602e-05" iyz="7.7720511771198031e-37" izz="3.438602e-05"/>
    </inertial>
  </link>
  <joint name="leg2_elbow" type="revolute">
    <parent link="leg2_proximal"/>
    <child link="leg2_distal"/>
    <origin xyz="0.15140677648775638 -5.6151878155168844e-19 9.3387658711930532e-16" rpy="0 0 0"/>
    <axis xyz="-6.0072011811789117e-15 0.22626137008728872 0.97406662626651108"/>
    <limit lower="-1.0562081575370759" upper="1.5617857204544181" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg2_distal">
    <inertial>
      <origin xyz="0.043768345390270094 0.1650440027542236 -0.038337297655903164" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="0.00028710210185947665" ixy="-7.2201649362394702e-05" ixz="1.6771382641363147e-05" iyy="3.3987583612587766e-05" iyz="6.3242420936218894e-05" izz="0.00029155911452793552"/>
    </inertial>
  </link>
  <joint name="leg2_tip_fixed" type="fixed">
    <parent link="leg2_distal"/>
    <child link="leg2_tip"/>
    <origin xyz="0.087536690780540188 0.33008800550844719 -0.076674595311806329" rpy="0 0 0"/>
  </joint>
  <link name="leg2_tip"/>
  <joint name="leg2_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg2_ball"/>
    <origin xyz="0.018710007260140001 0.0070665145811430003 0" rpy="0 0 0"/>
  </joint>
  <link name="leg2_ball"/>
  <!-- leg 3 -->
  <joint name="leg3_motor" type="revolute">
    <parent link="base"/>
    <child link="leg3_yoke"/>
    <origin xyz="-0.020088777703622 0.101916697406645 0" rpy="1.4427189062122907 -0.42972766612090751 -0.95271963440977103"/>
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
  <joint name="leg3_twist" type="revolute">
    <parent link="leg3_yoke"/>
    <child link="leg3_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 -6.6836167762111873e-18 -3.6074875656228643e-15"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg3_proximal">
    <inertial>
      <origin xyz="0.075703388243877803 -5.0597243568281048e-19 -2.730990317653093e-16" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="4.0999999999999999e-07" ixy="2.2708269726088681e-22" ixz="1.2256806967935373e-19" iyy="3.438602e-05" iyz="-8.191980067367505e-37" izz="3.438602e-05"/>
    </inertial>
  </link>
  <joint name="leg3_elbow" type="revolute">
    <parent link="leg3_proximal"/>
    <child link="leg3_distal"/>
    <origin xyz="0.15140677648775561 -1.011944871365621e-18 -5.461980635306186e-16" rpy="0 0 0"/>
    <axis xyz="3.512420998055729e-15 -0.22626137008728811 0.97406662626651119"/>
    <limit lower="-1.0562081575370734" upper="1.5617857204544205" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg3_distal">
    <inertial>
      <origin xyz="0.043768345390270427 0.16504400275422351 0.038337297655903151" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="0.00028710210185947638" ixy="-7.2201649362395217e-05" ixz="-1.6771382641363265e-05" iyy="3.3987583612588037e-05" iyz="-6.3242420936218826e-05" izz="0.00029155911452793552"/>
    </inertial>
  </link>
  <joint name="leg3_tip_fixed" type="fixed">
    <parent link="leg3_distal"/>
    <child link="leg3_tip"/>
    <origin xyz="0.087536690780540855 0.33008800550844702 0.076674595311806301" rpy="0 0 0"/>
  </joint>
  <link name="leg3_tip"/>
  <joint name="leg3_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg3_ball"/>
    <origin xyz="-0.0032352224865870001 0.019736598882844 0" rpy="0 0 0"/>
  </joint>
  <link name="leg3_ball"/>
  <!-- leg 4 -->
  <joint name="leg4_motor" type="revolute">
    <parent link="base"/>
    <child link="leg4_yoke"/>
    <origin xyz="-0.078218060172155005 0.068355740525638004 0" rpy="1.6988737473775024 -0.42972766612090663 -1.1416754679834251"/>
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
  <joint name="leg4_twist" type="revolute">
    <parent link="leg4_yoke"/>
    <child link="leg4_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 8.6250318461025349e-17 5.7213723516423474e-15"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg4_proximal">
    <inertial>
      <origin xyz="0.07570338824387797 6.5294413446131177e-18 4.3312727242416976e-16" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="4.0999999999999999e-07" ixy="-2.9304425450381664e-21" ixz="-1.9438946144684743e-19" iyy="3.438602e-05" iyz="-1.6766152955257798e-35" izz="3.438602e-05"/>
    </inertial>
  </link>
  <joint name="leg4_elbow" type="revolute">
    <parent link="leg4_proximal"/>
    <child link="leg4_distal"/>
    <origin xyz="0.15140677648775594 1.3058882689226235e-17 8.6625454484833951e-16" rpy="0 0 0"/>
    <axis xyz="-5.5925129794042121e-15 0.2262613700872885 0.97406662626651108"/>
    <limit lower="-1.0562081575370745" upper="1.5617857204544194" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg4_distal">
    <inertial>
      <origin xyz="0.043768345390270268 0.16504400275422357 -0.038337297655903137" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="0.00028710210185947655" ixy="-7.2201649362394946e-05" ixz="1.6771382641363194e-05" iyy="3.398758361258797e-05" iyz="6.3242420936218799e-05" izz="0.00029155911452793552"/>
    </inertial>
  </link>
  <joint name="leg4_tip_fixed" type="fixed">
    <parent link="leg4_distal"/>
    <child link="leg4_tip"/>
    <origin xyz="0.087536690780540535 0.33008800550844714 -0.076674595311806273" rpy="0 0 0"/>
  </joint>
  <link name="leg4_tip"/>
  <joint name="leg4_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg4_ball"/>
    <origin xyz="-0.015474784773553 0.012670084301701001 0" rpy="0 0 0"/>
  </joint>
  <link name="leg4_ball"/>
  <!-- leg 5 -->
  <joint name="leg5_motor" type="revolute">
    <parent link="base"/>
    <child link="leg5_yoke"/>
    <origin xyz="-0.078218060172156004 -0.068355740525638004 0" rpy="1.4427189062122909 -0.42972766612090507 1.141675467983424"/>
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
  <joint name="leg5_twist" type="revolute">
    <parent link="leg5_yoke"/>
    <child link="leg5_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 -2.8586937987443575e-18 -7.4908621791909261e-16"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg5_proximal">
    <inertial>
      <origin xyz="0.075703388243878164 -2.16412806516711e-19 -5.6708364783267393e-17" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="4.0999999999999999e-07" ixy="9.7127037680014271e-23" ixz="2.5450968321743449e-20" iyy="3.438602e-05" iyz="-7.2756525313407077e-38" izz="3.438602e-05"/>
    </inertial>
  </link>
  <joint name="leg5_elbow" type="revolute">
    <parent link="leg5_proximal"/>
    <child link="leg5_distal"/>
    <origin xyz="0.15140677648775633 -4.32825613033422e-19 -1.1341672956653479e-16" rpy="0 0 0"/>
    <axis xyz="7.2901307309562728e-16 -0.22626137008728728 0.9740666262665113"/>
    <limit lower="-1.0562081575370752" upper="1.5617857204544188" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg5_distal">
    <inertial>
      <origin xyz="0.043768345390269997 0.16504400275422362 0.038337297655903151" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="0.00028710210185947676" ixy="-7.2201649362394553e-05" ixz="-1.6771382641363103e-05" iyy="3.3987583612587692e-05" iyz="-6.3242420936218867e-05" izz="0.00029155911452793552"/>
    </inertial>
  </link>
  <joint name="leg5_tip_fixed" type="fixed">
    <parent link="leg5_distal"/>
    <child link="leg5_tip"/>
    <origin xyz="0.087536690780539994 0.33008800550844725 0.076674595311806301" rpy="0 0 0"/>
  </joint>
  <link name="leg5_tip"/>
  <joint name="leg5_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg5_ball"/>
    <origin xyz="-0.015474784773553 -0.012670084301701001 0" rpy="0 0 0"/>
  </joint>
  <link name="leg5_ball"/>
  <!-- leg 6 -->
  <joint name="leg6_motor" type="revolute">
    <parent link="base"/>
    <child link="leg6_yoke"/>
    <origin xyz="-0.020088777703622 -0.101916697406645 0" rpy="1.6988737473775026 -0.42972766612090735 0.95271963440976937"/>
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
  <joint name="leg6_twist" type="revolute">
    <parent link="leg6_yoke"/>
    <child link="leg6_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 -5.208810578997765e-17 2.31837405601537e-15"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg6_proximal">
    <inertial>
      <origin xyz="0.075703388243877817 -3.9432460955068581e-18 1.755087712570653e-16" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="4.0999999999999999e-07" ixy="1.7697465240823963e-21" ixz="-7.8769123294659325e-20" iyy="3.438602e-05" iyz="4.102934427156008e-36" izz="3.438602e-05"/>
    </inertial>
  </link>
  <joint name="leg6_elbow" type="revolute">
    <parent link="leg6_proximal"/>
    <child link="leg6_distal"/>
    <origin xyz="0.15140677648775563 -7.8864921910137161e-18 3.510175425141306e-16" rpy="0 0 0"/>
    <axis xyz="-2.2464652689854074e-15 0.22626137008728758 0.9740666262665113"/>
    <limit lower="-1.0562081575370734" upper="1.5617857204544205" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg6_distal">
    <inertial>
      <origin xyz="0.043768345390270372 0.16504400275422354 -0.038337297655903116" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="0.00028710210185947649" ixy="-7.2201649362395122e-05" ixz="1.6771382641363232e-05" iyy="3.398758361258797e-05" iyz="6.3242420936218785e-05" izz="0.00029155911452793552"/>
    </inertial>
  </link>
  <joint name="leg6_tip_fixed" type="fixed">
    <parent link="leg6_distal"/>
    <child link="leg6_tip"/>
    <origin xyz="0.087536690780540743 0.33008800550844708 -0.076674595311806232" rpy="0 0 0"/>
  </joint>
  <link name="leg6_tip"/>
  <joint name="leg6_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg6_ball"/>
    <origin xyz="-0.0032352224865870001 -0.019736598882844 0" rpy="0 0 0"/>
  </joint>
  <link name="leg6_ball"/>
</robot>
